// The files every run keeps in its output folder (include/wavetank/solver/io/run_files.hpp).
#include "wavetank/solver/io/run_files.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace wavetank::solver::io {

namespace fs = std::filesystem;

void check_output_folder(const fs::path& out) {
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec)
    throw std::runtime_error("run: cannot create the output folder " + out.string() + " (" +
                             ec.message() + "); expected a folder you can write to");
  const fs::path probe = out / ".wavetank-write-test";
  bool ok = false;
  {
    std::ofstream f(probe, std::ios::trunc);
    ok = static_cast<bool>(f << "x" << std::flush);
  }
  fs::remove(probe, ec);
  if (!ok)
    throw std::runtime_error("run: the output folder " + out.string() + " is not writable (" +
                             std::strerror(errno) + "); expected a folder you can write to");
}

void write_run_status(const fs::path& out, const char* status, double t, double t_end,
                      std::uint64_t steps, const std::string& reason) {
  std::string r;
  for (const char ch : reason) {
    if (ch == '"' || ch == '\\') r += '\\';
    r += ch == '\n' ? ' ' : ch;
  }
  const fs::path tmp = out / "run_status.json.tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f.precision(17);
    f << "{\"status\": \"" << status
      << "\", \"completed\": " << (std::strcmp(status, "completed") == 0 ? "true" : "false")
      << ", \"t\": " << t << ", \"t_end\": " << t_end << ", \"steps\": " << steps
      << ", \"reason\": \"" << r << "\"}\n";
    if (!f) return;  // the status is advisory: a full disk is reported by the writes it stops
  }
  std::error_code ec;
  fs::rename(tmp, out / "run_status.json", ec);
}

}  // namespace wavetank::solver::io
