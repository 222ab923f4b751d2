// Stopping a run from outside (SIGINT, SIGTERM): the signal handler only sets a flag; run_case
// checks it after every step, writes a checkpoint, flushes the outputs, marks run_status.json
// "interrupted" and throws RunInterrupted, so that a resumed run continues to the same result.
#pragma once

#include <stdexcept>
#include <string>

namespace wavetank::solver {

/// Asks the running run_case to stop after its current step. Async-signal-safe (a lock-free
/// atomic store): call it from a signal handler. `signal` is reported back in RunInterrupted.
void request_stop(int signal) noexcept;
/// The signal of a pending request, 0 when none.
int stop_requested() noexcept;
/// Clears a pending request (before a new run).
void clear_stop() noexcept;
/// Clears a pending request and makes SIGINT and SIGTERM call request_stop (the process's
/// handlers). A repeat within 2 s of the first is the same request (GNU `timeout` signals the
/// command and then its process group, so the command gets the signal twice); a signal after
/// that ends the process at once by the signal's default action. For the programs that run a
/// case: the CLI's `run`, the GPU benchmark's `--run`.
void install_stop_handlers();

/// Thrown by run_case after it stopped on request, with its checkpoint and outputs written.
struct RunInterrupted : std::runtime_error {
  RunInterrupted(const std::string& what, int sig) : std::runtime_error(what), signal(sig) {}
  int signal;
};

}  // namespace wavetank::solver
