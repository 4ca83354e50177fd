#pragma once

// How a team script plays (docs/TEAM_SCRIPTS.md): which script, which
// interpreter, where its output goes, on which clock, and how long lynxstack
// waits on it in wall time before it gives up on it.

#include <cstdint>
#include <optional>
#include <string>

namespace lynxstack::team {

// lockstep: match time advances only while every script waits (repeatable,
// faster than real time); realtime: at the wall clock's pace, as Gazebo did.
enum class Clock { kLockstep, kRealtime };
const char* ToString(Clock clock);
bool ParseClock(const std::string& text, Clock* clock);

// The least address space a script may be given: Python 3.11 with numpy
// takes about 80 MB of it.
inline constexpr double kMinScriptMemoryMb = 200.0;

struct ScriptConfig {
  std::string path;  // the script (absolute); empty for an external one
  // --red external: no process; the script is started by hand (an IDE) and
  // connects to a socket whose path lynxstack prints on stderr.
  bool external = false;
  std::string python{};  // empty: DefaultPython() (script_process.h)
  // "2020": the team's modules are read as Python 2.7, numpy behaves as 1.13
  // (docs/TEAM_SCRIPTS.md, "--compat 2020"); empty: as Python 3 runs them.
  std::string compat{};
  std::string log_path;  // its stdout and stderr, and lynxstack's lines about it
  Clock clock = Clock::kLockstep;
  // Wall time from the start to the script's first request, and (lockstep)
  // from a reply to the next request: beyond either it is stopped as hung.
  double connect_timeout_s = 10.0;
  double reply_timeout_s = 5.0;
  bool echo = false;  // also copy its log to stderr as it grows (--verbose)
  // Of the script's output, at most this much is kept in its log (the rest
  // dropped and counted), and its address space (RLIMIT_AS, for it and every
  // process it starts) at most this: MB (1e6 bytes), 0 for no cap.
  double log_mb = 10.0;
  double memory_mb = 4096.0;

  bool IsValid(std::string* why) const;
};

// What became of a script, for the result, the JSON and the scoreboard.
struct ScriptReport {
  std::string path;
  std::string exit = "not started";    // "exit N" or "signal SIGNAME"
  std::string error;                   // the last line of the exception it raised
  std::string failure;                 // what lynxstack saw go wrong (hung, exited, ...)
  std::optional<double> ended_s;       // match time at which it ended by itself
  int commands = 0;                    // set_pos, command and set_vel received
  int malformed = 0;                   // requests that were not well formed
  std::string compat;                  // "2020" or empty, as configured
  int ragged_arrays = 0;               // --compat 2020: ragged np.array calls made object arrays
  std::int64_t log_dropped_bytes = 0;  // its output beyond the log's cap
  std::string log_path;
};

}  // namespace lynxstack::team
