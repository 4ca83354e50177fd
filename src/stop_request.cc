#include "lynxstack/core/stop_request.h"

#include <atomic>

namespace lynxstack {
namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "a signal handler stores to it");

}  // namespace

void RequestStop() noexcept { stop_requested.store(true, std::memory_order_relaxed); }
bool StopRequested() noexcept { return stop_requested.load(std::memory_order_relaxed); }
void ClearStopRequest() noexcept { stop_requested.store(false, std::memory_order_relaxed); }

void ThrowIfStopRequested() {
  if (StopRequested()) throw Stopped();
}

}  // namespace lynxstack
