// The stop request of a run (stop.hpp): one lock-free atomic, safe to store from a signal
// handler (C++20 [support.signal]: lock-free atomics are signal-safe).
#include "wavetank/solver/stop.hpp"

#include <atomic>

namespace wavetank::solver {

namespace {
std::atomic<int> g_stop{0};
static_assert(std::atomic<int>::is_always_lock_free);
}  // namespace

void request_stop(int signal) noexcept { g_stop.store(signal, std::memory_order_relaxed); }
int stop_requested() noexcept { return g_stop.load(std::memory_order_relaxed); }
void clear_stop() noexcept { g_stop.store(0, std::memory_order_relaxed); }

}  // namespace wavetank::solver
