#pragma once

// A team script as a match policy (docs/TEAM_SCRIPTS.md): the script runs in
// its own Python process (ScriptProcess) and drives its arm through
// the course's ArmController, whose calls arrive here as requests
// (team/request.h) and are answered from the present tick's observation.
// Commands become set-points by the course's rules (CourseSetpoints).
//
// Lockstep: Step() answers requests until the script waits (a sleep that
// ends after this tick, or a request deferred to the next tick by the
// polling rule below); the script computes in no match time. Polling rule,
// within one tick: a request of a kind already answered this tick waits for
// the next tick, except the clock, which waits only after
// kMaxClockReadsInARow clock reads with nothing else between them; every
// sleep waits at least until the next tick; at most kMaxRequestsPerTick are
// read. So a loop that reads and commands without sleeping runs once a
// tick, and a busy wait on time.time() advances a tick every 8 reads.
// Realtime: requests are answered as they come, from the latest tick
// (ServeScriptsUntil between ticks); the script's time.sleep is the wall's.
//
// Whatever the script does, Step() returns within the wall-time budgets of
// ScriptConfig: a script that keeps lynxstack waiting longer, exits or
// closes its channel is stopped, and its arm holds its set-point from then
// on. A non-finite command is passed to the command guard once (which holds
// and counts it) and the arm keeps its last good set-point.

#include <optional>
#include <string>
#include <vector>

#include "lynxstack/control/policies/policy.h"
#include "lynxstack/core/course_setpoints.h"
#include "lynxstack/core/course_state.h"
#include "lynxstack/team/channel.h"
#include "lynxstack/team/listener.h"
#include "lynxstack/team/request.h"
#include "lynxstack/team/script_config.h"
#include "lynxstack/team/script_process.h"
#include "lynxstack/team/standins.h"

namespace lynxstack::team {

inline constexpr int kMaxRequestsPerTick = 64;
inline constexpr int kMaxClockReadsInARow = 8;

class ScriptPolicy final : public control::Policy {
 public:
  // Starts the script (a failure to start is in the report; the arm holds).
  ScriptPolicy(Team team, const ScriptConfig& config);
  ~ScriptPolicy() override;

  control::PolicyKind kind() const override { return control::PolicyKind::kScript; }
  JointCommand Step(const Observation& o) override;
  const control::PolicyStatistics& statistics() const override { return stats_; }

  // Realtime, before the start: answers requests (with no state yet) until
  // the script is ready (it waits for the start, has commanded, or is gone)
  // or `deadline`.
  bool ready() const;
  // Realtime: answers every request readable now.
  void ServeReadable();
  int fd() const { return channel_.fd(); }
  bool alive() const { return alive_; }
  // Realtime: whether its next request is read in this tick (alive, not
  // waiting on a reply, not at the tick's cap).
  bool wants_requests() const {
    return alive_ && !deferred_ && requests_this_tick_ < kMaxRequestsPerTick;
  }

  // Stops the script (closes its channel, then SIGTERM and SIGKILL to its
  // process group); its exit is in the report.
  void EndMatch();
  const ScriptReport& report() const { return report_; }

 private:
  struct Deferred {
    Request request;
    std::int64_t due_tick = 0;
  };
  // Whether the channel is open: an external script's connection accepted
  // by `deadline` (or it failed for good).
  bool Connected(WallClock::time_point deadline);
  void BeginTick(const Observation& o);
  void RunUntilWaiting();
  // Reads and handles one line; false when the script is waiting or gone.
  bool HandleNextLine(WallClock::time_point deadline);
  // Whether `r` may be answered this tick (the polling rule); else deferred.
  bool Admit(const Request& r);
  void Answer(const Request& r);
  void Reply(const std::string& json_line);
  void Fail(const std::string& failure);
  void Stopped();  // the report's part that is known once the process is stopped
  double ReplyTime() const;

  Team team_;
  ScriptConfig config_;
  StandinsDir standins_;
  ScriptProcess process_;
  LineChannel channel_;
  UnixListener listener_;  // external only
  ScriptReport report_;
  control::PolicyStatistics stats_;
  CourseSetpoints setpoints_;
  CourseObjects objects_;
  std::optional<Observation> tick_;  // the present tick; none before the start
  std::int64_t tick_index_ = -1;
  WallClock::time_point tick_wall_{}, launched_wall_{};
  bool alive_ = false, hello_ = false, arm_ = false, stopped_ = false, poison_ = false;
  bool waiting_for_start_ = false;
  std::optional<Deferred> deferred_;
  // The polling rule's state within the present tick.
  int requests_this_tick_ = 0;
  unsigned answered_kinds_ = 0;  // a bit per Op
  int clock_reads_in_a_row_ = 0;
};

// Realtime: answers the scripts' requests as they arrive until `deadline`.
void ServeScriptsUntil(const std::vector<ScriptPolicy*>& scripts, WallClock::time_point deadline);

}  // namespace lynxstack::team
