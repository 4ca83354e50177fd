#include "lynxstack/control/match.h"

#include <algorithm>
#include <chrono>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "lynxstack/control/script_policy.h"
#include "lynxstack/core/field_check.h"
#include "lynxstack/sim/recorders.h"

namespace lynxstack::control {

bool MatchOptions::IsValid(std::string* why) const {
  std::string sensing_why, turntable_why, knock_why;
  const bool sensing_ok = sensing.IsValid(&sensing_why);
  const bool turntable_ok = turntable.IsValid(&turntable_why);
  const bool knock_ok = knock.IsValid(&knock_why);
  FieldCheck check(why);
  check.Greater("duration_s", duration_s, 0.0)
      .AtMost("duration_s", duration_s, 3600.0)
      .Nested("sensing", sensing_ok, sensing_why)
      .Nested("turntable", turntable_ok, turntable_why)
      .Nested("knock", knock_ok, knock_why);
  for (const auto& [name, kind, policy] : {std::tuple{"red_options.script", red, &red_options},
                                           {"blue_options.script", blue, &blue_options}}) {
    if (kind != PolicyKind::kScript) continue;
    std::string script_why;
    const bool script_ok = policy->script.IsValid(&script_why);
    check.Nested(name, script_ok, script_why);
  }
  return check.ok();
}

namespace {

sim::ReplayBelief BeliefOf(const Policy& policy) {
  sim::ReplayBelief b;
  if (const std::optional<RateBelief> rate = policy.turntable_rate()) {
    b.omega_rad_per_s = rate->omega_rad_per_s;
    b.omega_std_rad_per_s = rate->omega_std_rad_per_s;
  }
  b.grasp_W = policy.planned_grasp_W();
  return b;
}

std::vector<sim::ReplaySkill> SkillsOf(const Policy& policy) {
  std::vector<sim::ReplaySkill> skills;
  for (const SkillRecord& r : policy.statistics().skills) {
    skills.push_back({r.t_start_s, r.t_end_s, r.skill, r.target, r.succeeded, r.failure});
  }
  return skills;
}

// A policy's name in the replay: a script by its file's name, so that the
// same script gives the same replay from any folder.
std::string ReplayName(PolicyKind kind, const PolicyOptions& options) {
  if (kind != PolicyKind::kScript) return ToString(kind);
  if (options.script.external) return "external";
  return "script:" + options.script.path.substr(options.script.path.rfind('/') + 1);
}

}  // namespace

MatchResult PlayMatch(const MatchOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("invalid match options: " + why);
  const auto wall_start = std::chrono::steady_clock::now();
  sim::SimConfig config;
  config.seed = options.seed;
  config.sensing = options.sensing;
  config.turntable = options.turntable;
  config.knock = options.knock;
  config.match_duration_s = options.duration_s;
  sim::CourseSim world(config);
  std::optional<sim::ReplayWriter> replay;
  if (!options.replay_path.empty()) replay.emplace(options.replay_path, world);

  PolicyOptions red_options = options.red_options, blue_options = options.blue_options;
  red_options.script.clock = blue_options.script.clock = options.clock;
  // Both scripts (if any) start here, before either is waited for.
  std::unique_ptr<Policy> red = MakePolicy(options.red, Team::kRed, red_options);
  std::unique_ptr<Policy> blue = MakePolicy(options.blue, Team::kBlue, blue_options);
  std::vector<ScriptPolicy*> scripts;
  for (Policy* p : {red.get(), blue.get()}) {
    if (auto* s = dynamic_cast<ScriptPolicy*>(p)) scripts.push_back(s);
  }
  // Only a script can tell the clocks apart: built-in policies run as fast as they go.
  const bool realtime = options.clock == team::Clock::kRealtime && !scripts.empty();
  if (realtime) {  // the start signal, when every script is ready for it
    while (!std::all_of(scripts.begin(), scripts.end(), [](auto* s) { return s->ready(); })) {
      ServeScriptsUntil(scripts, team::WallClock::now() + std::chrono::milliseconds(5));
    }
  }
  const auto clock_start = team::WallClock::now();
  double realtime_max_late_s = 0.0;
  CommandGuard red_guard(LynxModel::Al5d()), blue_guard(LynxModel::Al5d());
  const auto write_frame = [&] {
    const sim::ReplayBeliefs beliefs{BeliefOf(*red), BeliefOf(*blue)};
    replay->WriteFrame(world, &beliefs);
  };
  if (replay) write_frame();
  while (!world.match_over()) {
    if (realtime) {
      const auto due = clock_start + std::chrono::duration_cast<team::WallClock::duration>(
                                         std::chrono::duration<double>(world.time_s()));
      ServeScriptsUntil(scripts, due);
      // A tick that starts late delays the commands that came before it.
      const double late_s = std::chrono::duration<double>(team::WallClock::now() - due).count();
      realtime_max_late_s = std::max(realtime_max_late_s, late_s);
    }
    // Both observe the same instant; both commands apply over the next period.
    const sim::Observation o_red = world.Observe(Team::kRed);
    const sim::Observation o_blue = world.Observe(Team::kBlue);
    world.SetCommand(Team::kRed, red_guard.Apply(red->Step(o_red)));
    world.SetCommand(Team::kBlue, blue_guard.Apply(blue->Step(o_blue)));
    world.Step();
    if (replay) write_frame();
  }
  for (ScriptPolicy* s : scripts) s->EndMatch();
  if (replay) {
    replay->WriteSkills(Team::kRed, ReplayName(options.red, red_options), SkillsOf(*red));
    replay->WriteSkills(Team::kBlue, ReplayName(options.blue, blue_options), SkillsOf(*blue));
    replay->Finish(world);
  }

  MatchResult result;
  result.score = world.Score();
  result.red = {options.red, red->statistics(), red_guard.statistics(), std::nullopt};
  result.blue = {options.blue, blue->statistics(), blue_guard.statistics(), std::nullopt};
  for (TeamResult* t : {&result.red, &result.blue}) {
    auto* s = dynamic_cast<const ScriptPolicy*>(t == &result.red ? red.get() : blue.get());
    if (s) t->script = s->report();
  }
  result.events = world.events();
  result.final_blocks = world.TrueBlockStates();
  result.sim_time_s = world.time_s();
  if (realtime) result.realtime_max_late_s = realtime_max_late_s;
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace lynxstack::control
