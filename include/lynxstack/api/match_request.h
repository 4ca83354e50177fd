#pragma once

// A match, and a series of matches, as the command's flags and the Python
// package's arguments name them: the policies by name, the sensing and the
// fault by name, the seeds. Each is turned into the options the match
// module plays, every value checked (BadRequest: one line that names the
// command's flag).

#include <cstdint>
#include <string>

#include "lynxstack/api/bad_request.h"
#include "lynxstack/api/team_policy.h"
#include "lynxstack/match/match_options.h"

namespace lynxstack::api {

// `lynxstack match`'s flags; lynxstack.match()'s arguments.
struct MatchRequest {
  std::string red = "optimal", blue = "seed";
  // Whether blue was named: a fault that is blue's policy (sweeper,
  // rammer) takes blue's place, and refuses a blue named beside it.
  bool blue_given = false;
  std::uint64_t seed = 1;
  double duration_s = 60.0;
  std::string sensing = "camera";  // camera or exact
  std::string fault = "none";      // trials/trial_settings.h's faults
  std::string replay;              // a path, or empty: none
  bool echo = false;               // copy a script's output to stderr as it comes
  ScriptSettings script{"realtime"};
};

// The options the match plays; *blue_name, if given, blue's policy as
// played (a fault's, when the fault is blue's policy).
match::MatchOptions MatchOptionsFor(const MatchRequest& request, std::string* blue_name = nullptr);

// The checks of the settings every request shares, each naming the
// command's flag (`command`: "match", "bench match", ...): the match's
// length, the sensing preset by name, a script team's settings.
void CheckDuration(const std::string& command, double duration_s);
sim::SensingConfig SensingNamed(const std::string& command, const std::string& name);

// `lynxstack bench match`'s flags; lynxstack.bench_match()'s arguments.
struct BenchMatchRequest {
  std::string red = "optimal", blue = "seed";
  std::uint64_t first = 1, last = 50;
  double duration_s = 60.0;
  std::string sensing = "camera";
  std::string blocks = "all";  // which blocks red may take: all, static, dynamic
  // The optimal policies' trackers re-solve on every N-th update.
  int tracker_solve_every = match::PolicyOptions{}.tracker_solve_every;
  bool vs_idle = false;    // also each seed with both arms idle, right after it
  bool per_match = false;  // a row per match in the result
  ScriptSettings script{"lockstep"};
};

// The options each of the series' matches plays (its seed aside).
match::MatchOptions BenchMatchOptions(const BenchMatchRequest& request);

}  // namespace lynxstack::api
