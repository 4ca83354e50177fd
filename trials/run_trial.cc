#include "lynxstack/trials/run_trial.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/match/match.h"
#include "lynxstack/match/match_series.h"
#include "lynxstack/match/match_session.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::trials {
namespace {

using control::PolicyKind;

struct Preset {
  double duration_s;
  control::BlockSet blocks;
};

Preset PresetOf(TrialTest test) {
  switch (test) {
    case TrialTest::kStatic:
      return {150.0, control::BlockSet::kStaticOnly};
    case TrialTest::kDynamic:
      return {150.0, control::BlockSet::kDynamicOnly};
    case TrialTest::kUntimed:
      return {150.0, control::BlockSet::kAll};
    case TrialTest::kMatch:
    case TrialTest::kIntercept:
      break;
  }
  return {60.0, control::BlockSet::kAll};
}

TrialRow Header(const TrialSettings& s, int index, SensingPreset sensing) {
  TrialRow r;
  r.index = index;
  r.seed = s.first_seed + std::uint64_t(index);
  r.test = ToString(s.test);
  r.policy = s.PolicyName();
  r.opponent = s.OpponentName();
  r.sensing = ToString(sensing);
  return r;
}

// safe_holds counts the policy's own holds and the command guard's.
void FillStatistics(const control::PolicyStatistics& st, const control::GuardStatistics& guard,
                    TrialRow* r) {
  r->picks_attempted = st.picks_attempted;
  r->picks_succeeded = st.picks_succeeded;
  r->failed_picks = st.picks_attempted - st.picks_succeeded + st.interceptions_attempted -
                    st.interceptions_succeeded;
  r->drops = st.drops;
  r->interceptions_attempted = st.interceptions_attempted;
  r->interceptions_closed = st.interceptions_closed;
  r->interceptions_succeeded = st.interceptions_succeeded;
  r->collisions = st.collisions;
  r->safe_holds = st.safe_holds + guard.held();
  r->planner_solves = int(st.planner_solve_ms.size());
  if (!st.planner_solve_ms.empty()) {
    std::vector<double> ms = st.planner_solve_ms;
    std::sort(ms.begin(), ms.end());
    r->planner_ms_median = ms[ms.size() / 2];
    r->planner_ms_max = ms.back();
  }
}

TrialRow MatchTrial(const TrialSettings& s, int index) {
  const SensingPreset sensing = s.sensing.value_or(SensingPreset::kExact);
  TrialRow r = Header(s, index, sensing);
  const Preset preset = PresetOf(s.test);
  match::MatchOptions o;
  o.seed = r.seed;
  o.duration_s = preset.duration_s;
  o.sensing = MakeSensing(sensing);
  o.red = s.policy;
  o.blue = s.Opponent();
  o.red_options.blocks = preset.blocks;
  o.clock = s.clock;
  for (const auto& [options, path, colour] :
       {std::tuple{&o.red_options, &s.policy_script, "red"},
        std::tuple{&o.blue_options, &s.opponent_script, "blue"}}) {
    if (path->empty()) continue;
    options->script.path = *path;
    options->script.python = s.python;
    options->script.compat = s.compat;
    options->script.log_mb = s.script_log_mb;
    options->script.memory_mb = s.script_memory_mb;
    options->script.reply_timeout_s = options->script.connect_timeout_s = s.script_timeout_s;
    options->script.log_path =
        s.script_log_dir + "/seed-" + std::to_string(r.seed) + "." + colour + ".log";
  }
  ApplyFault(s.fault, kRateStepInMatchS, &o.sensing, &o.turntable, &o.knock);
  const match::MatchResult result = match::PlayMatch(o);
  const match::MatchSummary m = match::Summarise(r.seed, result);
  r.score = m.red.score;
  r.opponent_score = m.blue.score;
  r.blocks = m.red.blocks;
  r.static_blocks = m.red.static_blocks;
  r.dynamic_blocks = m.red.dynamic_blocks;
  r.white_faces = m.red.white_up;
  // The report's stack height: the top face above the goal plate.
  r.stack_height_mm = m.red.blocks > 0 ? m.red.max_altitude_mm + 10 : 0;
  r.tower_standing = m.red.tower_standing;
  r.last_place_s = m.red.last_place_s;
  r.longest_idle_s = m.red.longest_idle_s;
  r.longest_stall_s = m.red.stats.longest_stall_s;
  r.trailing_stall_s = m.red.stats.trailing_stall_s;
  r.blocks_left_on_platforms = m.red.blocks_left_on_platforms;
  FillStatistics(m.red.stats, m.red.guard, &r);
  r.wall_time_s = result.wall_time_s;
  return r;
}

TrialRow InterceptTrial(const TrialSettings& s, int index) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::uint64_t seed = s.first_seed + std::uint64_t(index);
  const InterceptCase c = DrawInterceptCase(seed, s.sensing);
  TrialRow r = Header(s, index, c.sensing);
  r.rate_rad_per_s = c.rate_rad_per_s;
  r.radius_m = c.radius_m;
  r.phase_rad = c.phase_rad;

  match::MatchOptions m;
  m.seed = seed;
  m.sensing = MakeSensing(c.sensing);
  m.duration_s = s.intercept_time_s;
  ApplyFault(s.fault, kRateStepInInterceptS, &m.sensing, &m.turntable, &m.knock);
  m.turntable.rate_rad_per_s = c.rate_rad_per_s;
  if (s.fault == Fault::kRateStep) {
    // From the case's rate to 1.6 times it (as 0.5 -> 0.8).
    m.turntable.step_rate_rad_per_s = 1.6 * c.rate_rad_per_s;
  }
  const std::string block = "cube_dynamic1";
  m.initial_blocks = {
      {block, MakePose(RotZ(c.yaw_rad),
                       Eigen::Vector3d(c.radius_m * std::cos(c.phase_rad),
                                       c.radius_m * std::sin(c.phase_rad),
                                       course::kTurntableTopZM + 0.5 * course::kBlockEdgeM))}};
  m.red = s.policy;
  m.blue = s.Opponent();
  m.red_options.blocks = control::BlockSet::kDynamicOnly;
  // Played until red lifts the block (or the time is up).
  match::MatchSession session({m, false});
  const control::Policy& red = session.policy(Team::kRed);
  std::optional<control::RateBelief> belief;
  std::string why;
  while (!session.over() && red.statistics().interceptions_succeeded == 0) {
    session.Step(std::nullopt, std::nullopt, &why);
    if (!r.time_to_grasp_s) {
      belief = red.turntable_rate();
      for (const sim::SimEvent& e : session.world().events()) {
        if (e.kind == sim::SimEventKind::kGrasp && e.arm == "red" && e.block == block) {
          r.time_to_grasp_s = e.t_s;
          break;
        }
      }
    }
  }
  const match::MatchResult result = session.Finish();
  const control::PolicyStatistics& st = result.red.stats;
  FillStatistics(st, result.red.guard, &r);
  r.lifted = st.interceptions_succeeded > 0;
  r.replans = std::max(0, int(st.planner_solve_ms.size()) - 1);
  // An estimate without information on the rate has an infinite standard
  // deviation: left empty (the CSV holds finite numbers; found by the fault
  // trials, whose rows of such trials were refused as unreadable).
  if (belief) {
    r.omega_estimate_rad_per_s = belief->omega_rad_per_s;
    if (std::isfinite(belief->omega_std_rad_per_s)) {
      r.omega_std_rad_per_s = belief->omega_std_rad_per_s;
    }
  }
  r.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return r;
}

}  // namespace

TrialRow RunTrial(const TrialSettings& settings, int index) {
  std::string why;
  if (!settings.IsValid(&why)) throw std::invalid_argument("invalid trial settings: " + why);
  if (index < 0 || index >= settings.trials) {
    throw std::invalid_argument("trial index " + std::to_string(index) + " not in [0, " +
                                std::to_string(settings.trials) + ")");
  }
  return settings.test == TrialTest::kIntercept ? InterceptTrial(settings, index)
                                                : MatchTrial(settings, index);
}

TrialRow UnfinishedRow(const TrialSettings& settings, int index, TrialStatus status,
                       const std::string& why, double wall_time_s) {
  SensingPreset sensing = settings.sensing.value_or(SensingPreset::kExact);
  TrialRow r;
  if (settings.test == TrialTest::kIntercept) {
    const InterceptCase c =
        DrawInterceptCase(settings.first_seed + std::uint64_t(index), settings.sensing);
    sensing = c.sensing;
    r = Header(settings, index, sensing);
    r.rate_rad_per_s = c.rate_rad_per_s;
    r.radius_m = c.radius_m;
    r.phase_rad = c.phase_rad;
  } else {
    r = Header(settings, index, sensing);
  }
  r.status = status;
  r.message = why;
  r.wall_time_s = wall_time_s;
  return r;
}

ShardRange Shard(int trials, int k, int n) {
  const int base = trials / n, extra = trials % n;
  ShardRange s;
  s.begin = k * base + std::min(k, extra);
  s.end = s.begin + base + (k < extra ? 1 : 0);
  return s;
}

}  // namespace lynxstack::trials
