#pragma once

// A request to stop a long run early: Ctrl-C in the Python module, which
// turns SIGINT into this request while a command runs (Python's own handler
// only notes the signal for the interpreter, which a batch running without
// the GIL never returns to). A match polls it once per control tick and the
// trials' worker pool while it waits on its workers (killing them); both
// then throw Stopped. In the command-line tool only `tournament` sets it
// (its games played so far are kept); elsewhere SIGINT ends the process
// group as usual.

#include <stdexcept>

namespace lynxstack {

// Async-signal-safe (a lock-free atomic store).
void RequestStop() noexcept;
bool StopRequested() noexcept;
void ClearStopRequest() noexcept;

class Stopped : public std::runtime_error {
 public:
  Stopped() : std::runtime_error("stopped on request (Ctrl-C)") {}
};

// Throws Stopped if a stop was requested.
void ThrowIfStopRequested();

}  // namespace lynxstack
