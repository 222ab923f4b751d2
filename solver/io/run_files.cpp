// The files every run keeps in its output folder (include/wavetank/solver/io/run_files.hpp).
#include "wavetank/solver/io/run_files.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include "wavetank/solver/io/excluded_series.hpp"

namespace wavetank::solver::io {

namespace fs = std::filesystem;

void truncate_rows_after(const fs::path& file, double t_keep) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("resume: no " + file.string() + " to continue");
  std::vector<std::string> keep;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    // The header first; times are written to 9 significant digits: compare with that margin.
    if (keep.empty() || std::strtod(line.c_str(), nullptr) <= t_keep * (1.0 + 1e-8) + 1e-12)
      keep.push_back(line);
  }
  in.close();
  std::ofstream out(file, std::ios::trunc);
  for (const auto& l : keep) out << l << '\n';
  if (!out) throw std::runtime_error("resume: cannot rewrite " + file.string());
}

std::ofstream open_excluded_log(const fs::path& out, bool resume, double t_checkpoint) {
  const fs::path file = out / "excluded.csv";
  if (resume && fs::exists(file))
    truncate_rows_after(file, t_checkpoint);
  else
    std::ofstream(file, std::ios::trunc) << excluded_header() << '\n';
  std::ofstream log(file, std::ios::app);
  if (!log) throw std::runtime_error("run: cannot write " + file.string());
  return log;
}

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

void check_series(const fs::path& out, std::initializer_list<const std::ofstream*> s, double t,
                  double t_end, std::uint64_t steps) {
  for (const std::ofstream* f : s) {
    if (!f->is_open() || *f) continue;
    std::ostringstream why;
    why.precision(9);
    why << "run: writing the series in " << out.string() << " failed at t = " << t << " s ("
        << (errno ? std::strerror(errno) : "a write failed")
        << "); the rows before it and the last checkpoint are kept";
    write_run_status(out, "failed", t, t_end, steps, why.str());
    throw std::runtime_error(why.str());
  }
}

void write_run_status(const fs::path& out, const char* status, double t, double t_end,
                      std::uint64_t steps, const std::string& reason, const std::string& device) {
  // JSON has no NaN or infinity: such a time is written as null, with a note that says why
  // (docs/json.md).
  nlohmann::json notes = nlohmann::json::array();
  auto number = [&](const char* key, double v) -> nlohmann::json {
    if (std::isfinite(v)) return v;
    notes.push_back(std::string(key) + " was " + (std::isnan(v) ? "NaN" : "infinite") +
                    ", written as null (JSON has no such number)");
    return nullptr;
  };
  std::string r = reason;
  std::replace(r.begin(), r.end(), '\n', ' ');
  nlohmann::json doc = {{"schema_version", kRunStatusSchemaVersion},
                        {"status", status},
                        {"completed", std::strcmp(status, "completed") == 0},
                        {"t", number("t", t)},
                        {"t_end", number("t_end", t_end)},
                        {"steps", steps},
                        {"reason", r},
                        {"units", {{"t", "s"}, {"t_end", "s"}, {"steps", "1"}}}};
  if (!device.empty()) doc["device"] = device;
  if (!notes.empty()) doc["notes"] = notes;
  const fs::path tmp = out / "run_status.json.tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    // Invalid UTF-8 in a reason (a file name) is replaced, not thrown: the status must be written.
    f << doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
    if (!f) return;  // the status is advisory: a full disk is reported by the writes it stops
  }
  std::error_code ec;
  fs::rename(tmp, out / "run_status.json", ec);
}

}  // namespace wavetank::solver::io
