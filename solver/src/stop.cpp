// The stop request of a run (stop.hpp): one lock-free atomic, safe to store from a signal
// handler (C++20 [support.signal]: lock-free atomics are signal-safe).
#include "wavetank/solver/stop.hpp"

#include <atomic>
#include <csignal>

namespace wavetank::solver {

namespace {
std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) { request_stop(sig); }
}  // namespace

void request_stop(int signal) noexcept { g_stop.store(signal, std::memory_order_relaxed); }
int stop_requested() noexcept { return g_stop.load(std::memory_order_relaxed); }
void clear_stop() noexcept { g_stop.store(0, std::memory_order_relaxed); }

void install_stop_handlers() {
  clear_stop();
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

}  // namespace wavetank::solver
