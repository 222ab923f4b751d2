// The stop request of a run (stop.hpp): one lock-free atomic, safe to store from a signal
// handler (C++20 [support.signal]: lock-free atomics are signal-safe), and the time of the
// first request, so that the same request delivered twice is one request.
#include "wavetank/solver/stop.hpp"

#include <signal.h>
#include <time.h>

#include <atomic>
#include <cstdint>

namespace wavetank::solver {

namespace {
std::atomic<int> g_stop{0};
std::atomic<std::int64_t> g_first_ns{0};  ///< CLOCK_MONOTONIC of the first request, 0: none
static_assert(std::atomic<int>::is_always_lock_free);
static_assert(std::atomic<std::int64_t>::is_always_lock_free);

/// GNU timeout sends its signal to the command and then to its own process group, which the
/// command is in: a run stopped by `timeout -s INT` gets SIGINT twice, a few microseconds
/// apart (a batch scheduler may do the same with SIGTERM). Within this window a repeat is
/// that one request; later, it is a second one: stop at once.
constexpr std::int64_t kRepeatWindowNs = 2'000'000'000;

extern "C" void on_stop_signal(int sig) {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);  // async-signal-safe (POSIX.1-2008, 2.4.3)
  const std::int64_t now = std::int64_t(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
  std::int64_t first = 0;
  if (g_first_ns.compare_exchange_strong(first, now == 0 ? 1 : now)) {
    request_stop(sig);
    return;
  }
  if (now - first < kRepeatWindowNs) return;
  // A second request: the signal's default action (the process ends by that signal).
  ::signal(sig, SIG_DFL);
  ::raise(sig);
}
}  // namespace

void request_stop(int signal) noexcept { g_stop.store(signal, std::memory_order_relaxed); }
int stop_requested() noexcept { return g_stop.load(std::memory_order_relaxed); }
void clear_stop() noexcept {
  g_stop.store(0, std::memory_order_relaxed);
  g_first_ns.store(0, std::memory_order_relaxed);
}

void install_stop_handlers() {
  clear_stop();
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // the outputs' writes go on after the handler
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace wavetank::solver
