// The files every `wavetank run` keeps in its output folder whatever the backend (CPU in
// src/run.cpp, CUDA in cuda/run_cuda.cpp): the folder check before the set-up and
// run_status.json, which says whether the run is running, completed, interrupted or failed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <string>

namespace wavetank::solver::io {

/// The output folder exists (created if missing) and takes a file; checked before the
/// (possibly long) set-up, so that an unwritable or missing folder is an error before the
/// run, not after it. Throws std::runtime_error naming the folder and what was expected.
void check_output_folder(const std::filesystem::path& out);

/// The "schema_version" of run_status.json (docs/json.md): raised when a key changes meaning
/// or goes away.
inline constexpr int kRunStatusSchemaVersion = 1;

/// Writes OUT/run_status.json with the JSON library, replaced atomically (temporary file, then
/// rename): schema_version, status ("running", "completed", "interrupted" or "failed"),
/// completed, the simulated time t and end time t_end [s] (null, with a line in "notes", where
/// not finite), the steps done, the reason (empty unless interrupted or failed), "units", and
/// the device the run uses where given (Backend::device_name: "CPU (2 threads)" or the GPU's
/// name with its CUDA ordinal). Advisory: a write that fails (full disk) is left to the series
/// writes to report.
void write_run_status(const std::filesystem::path& out, const char* status, double t, double t_end,
                      std::uint64_t steps, const std::string& reason,
                      const std::string& device = "");

/// --resume: keeps the header and the rows of a series CSV whose time (first field) is
/// <= t_keep [s], within the 9 significant digits the runs write. Throws std::runtime_error
/// naming the file when it is missing (a resumed run continues its own outputs).
void truncate_rows_after(const std::filesystem::path& file, double t_keep);

/// The series streams of a run (gauges, probes, bodies, lines, excluded): when one has failed
/// (a full disk, a file that cannot take more), writes run_status.json "failed" and throws
/// std::runtime_error saying where and when, that the rows before it and the last checkpoint
/// are kept. Call it after each output row and once more after the final flush (a stream that
/// is buffered fails only when its buffer is written). Streams not opened are skipped.
void check_series(const std::filesystem::path& out, std::initializer_list<const std::ofstream*> s,
                  double t, double t_end, std::uint64_t steps);

/// OUT/excluded.csv opened for appending: a new run (or a resumed one from before the file
/// existed) gets the header; a resumed run keeps the rows up to t_checkpoint [s], the
/// particles its checkpoint no longer holds. Throws std::runtime_error naming the file.
std::ofstream open_excluded_log(const std::filesystem::path& out, bool resume, double t_checkpoint);

}  // namespace wavetank::solver::io
