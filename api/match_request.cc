#include "lynxstack/api/match_request.h"

#include <cmath>

#include "lynxstack/trials/trial_settings.h"

namespace lynxstack::api {
void CheckDuration(const std::string& command, double duration_s) {
  if (!(duration_s >= 0.02 && duration_s <= 3600.0)) {
    throw BadRequest(command + ": --duration: " + std::to_string(duration_s) +
                     " s is not in [0.02, 3600]");
  }
}

sim::SensingConfig SensingNamed(const std::string& command, const std::string& name) {
  if (name == "camera") return sim::SensingConfig::Camera();
  if (name == "exact") return sim::SensingConfig::Exact();
  throw BadRequest(command + ": --sensing: not exact or camera: '" + name + "'");
}

match::MatchOptions MatchOptionsFor(const MatchRequest& r, std::string* blue_name) {
  CheckDuration("match", r.duration_s);
  match::MatchOptions options;
  options.seed = r.seed;
  options.duration_s = r.duration_s;
  options.sensing = SensingNamed("match", r.sensing);
  options.replay_path = r.replay;
  options.clock = ClockOf(r.script);
  ParseTeamPolicy("match: --red", r.red, Team::kRed, ScriptLogBase(r.replay, r.red), r.script,
                  &options.red, &options.red_options);
  ParseTeamPolicy("match: --blue", r.blue, Team::kBlue, ScriptLogBase(r.replay, r.blue), r.script,
                  &options.blue, &options.blue_options);
  options.red_options.script.echo = options.blue_options.script.echo = r.echo;
  if (blue_name != nullptr) *blue_name = r.blue;
  trials::Fault fault;
  if (!trials::ParseFault(r.fault, &fault)) {
    throw BadRequest(
        "match: --fault: not none, dropouts, latency, noise, rate-step, knock, "
        "sweeper or rammer: '" +
        r.fault + "'");
  }
  if (fault == trials::Fault::kSweeper || fault == trials::Fault::kRammer) {
    if (r.blue_given)
      throw BadRequest("match: --fault " + r.fault + " is blue's policy; drop --blue");
    options.blue = fault == trials::Fault::kSweeper ? control::PolicyKind::kSweeper
                                                    : control::PolicyKind::kRammer;
    if (blue_name != nullptr) *blue_name = control::ToString(options.blue);
  }
  trials::ApplyFault(fault, trials::kRateStepInMatchS, &options.sensing, &options.turntable,
                     &options.knock);
  std::string why;
  if (!options.IsValid(&why)) throw BadRequest("match: " + why);
  return options;
}

match::MatchOptions BenchMatchOptions(const BenchMatchRequest& r) {
  if (r.last < r.first) throw BadRequest("bench match: --last must not be before --first");
  CheckDuration("bench match", r.duration_s);
  if (r.tracker_solve_every < 1 || r.tracker_solve_every > 100) {
    throw BadRequest("bench match: --tracker-solve-every: " +
                     std::to_string(r.tracker_solve_every) + " is not in [1, 100]");
  }
  match::MatchOptions o;
  o.clock = ClockOf(r.script);
  ParseTeamPolicy("bench match: --red", r.red, Team::kRed, ScriptLogBase("", r.red), r.script,
                  &o.red, &o.red_options);
  ParseTeamPolicy("bench match: --blue", r.blue, Team::kBlue, ScriptLogBase("", r.blue), r.script,
                  &o.blue, &o.blue_options);
  if (!control::ParseBlockSet(r.blocks, &o.red_options.blocks)) {
    throw BadRequest("bench match: --blocks: not all, static or dynamic: '" + r.blocks + "'");
  }
  o.red_options.tracker_solve_every = o.blue_options.tracker_solve_every = r.tracker_solve_every;
  o.duration_s = r.duration_s;
  o.sensing = SensingNamed("bench match", r.sensing);
  return o;
}

}  // namespace lynxstack::api
