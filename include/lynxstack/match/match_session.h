#pragma once

// A match one control tick at a time: PlayMatch's loop (match.h) opened up
// for a controller that lives outside the library, such as the Python
// module's Simulator. Each team is driven by its policy or, when its kind
// is PolicyKind::kCommanded, by the command handed to Step for it. Every
// tick runs as in PlayMatch: both teams observe the same instant (red
// first), both commands pass their command guard and apply over the next
// period. A session stepped to the end with built-in policies is
// PlayMatch's match, bit for bit (PlayMatch is this loop).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/control/motion/command_guard.h"
#include "lynxstack/match/match_options.h"
#include "lynxstack/match/match_result.h"
#include "lynxstack/sim/recorders.h"

namespace lynxstack::team {
class ScriptPolicy;
}

namespace lynxstack::match {

struct SessionOptions {
  MatchOptions match;  // red/blue may be PolicyKind::kCommanded
  // Keep the replay in memory (SaveReplay) instead of writing it to
  // match.replay_path as the match goes.
  bool replay_in_memory = false;
};

class MatchSession {
 public:
  // Builds the world and the policies (a script's process starts here).
  // Throws std::invalid_argument for invalid options, std::runtime_error if
  // the replay cannot be written.
  explicit MatchSession(const SessionOptions& options);
  ~MatchSession();
  MatchSession(const MatchSession&) = delete;
  MatchSession& operator=(const MatchSession&) = delete;

  bool over() const;
  double time_s() const;  // match clock
  bool commanded(Team team) const;

  // What `team` observes at this tick: the sensing since its previous
  // tick. Both teams' observations are taken together, once per tick, the
  // first time either is asked for (or by Step).
  const Observation& observation(Team team);

  // One control period. A commanded team's command is required (false with
  // `why` set if it is missing, or given for a team its policy drives; a
  // non-finite command is the command guard's to hold, as a policy's is).
  // False after the end, and after Finish.
  bool Step(const std::optional<JointCommand>& red, const std::optional<JointCommand>& blue,
            std::string* why);

  // The referee's score of the world now.
  MatchScore Score() const;
  const sim::CourseSim& world() const;
  // The team's policy, as it stands (its statistics, its belief).
  const control::Policy& policy(Team team) const;
  // The teams' scripts, for a realtime clock's ServeScriptsUntil.
  const std::vector<team::ScriptPolicy*>& scripts() const;

  // replay_in_memory: the replay of the match so far, finished (skills,
  // final line) as if it ended now, written to `path`. The session goes on.
  // Throws std::runtime_error if it cannot be written, std::logic_error
  // without replay_in_memory.
  void SaveReplay(const std::string& path) const;

  // The match's result so far (the scripts are told the match ended and a
  // file replay gets its end: call once, after the last Step).
  MatchResult Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lynxstack::match
