// Input hashes and stage stamps (stamp.hpp).
#include "wavetank/pipeline/stamp.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace wavetank::pipeline {

std::uint64_t fnv1a(const std::string& bytes, std::uint64_t h) {
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t hash_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read (for its input hash)");
  std::uint64_t h = 14695981039346656037ull;
  std::string buf(1 << 16, '\0');
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h = fnv1a(buf.substr(0, static_cast<std::size_t>(in.gcount())), h);
  }
  return h;
}

std::string hex(std::uint64_t h) {
  char s[17];
  std::snprintf(s, sizeof s, "%016llx", static_cast<unsigned long long>(h));
  return s;
}

std::optional<Stamp> read_stamp(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  Stamp s;
  std::string line;
  while (std::getline(in, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    if (k == "inputs")
      s.inputs = v;
    else
      s.values[k] = v;
  }
  if (s.inputs.empty()) return std::nullopt;
  return s;
}

void write_stamp(const std::filesystem::path& file, const Stamp& s) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file);
  if (!out) throw std::runtime_error(file.string() + ": cannot write the stage stamp");
  out << "inputs=" << s.inputs << '\n';
  for (const auto& [k, v] : s.values) out << k << '=' << v << '\n';
}

}  // namespace wavetank::pipeline
