#pragma once

// What one batch of trials plays: a test preset and the trials' seeds.
//
// The first four presets are the seed report's four tests (its Table 1),
// red playing `policy`:
//   static   static blocks only, 150 s, alone
//   dynamic  turntable blocks only, 150 s, alone
//   untimed  every block, 150 s, alone
//   match    a 60 s match against `opponent` (seed by default)
// on exact sensing by default (as the course ran). `intercept` isolates the
// interception: red alone with one block on the turntable, the rate drawn
// from 0.3 to 1.0 rad/s in either direction, the block's radius from 10 to
// 80 mm and its phase from the whole circle, the sensing preset (unless
// fixed) camera or exact with even odds; the trial ends when the block is
// lifted or after intercept_time_s.
//
// Trial i (0-based) plays seed first_seed + i, and everything it draws
// comes from that seed alone: a trial's result does not depend on which
// process runs it, or in which order.

#include <cstdint>
#include <optional>
#include <string>

#include "lynxstack/control/policies/policy.h"
#include "lynxstack/sim/sim_config.h"
#include "lynxstack/team/script_config.h"

namespace lynxstack::trials {

enum class TrialTest { kStatic, kDynamic, kUntimed, kMatch, kIntercept };

const char* ToString(TrialTest test);
// "static", "dynamic", "untimed", "match", "intercept"; false otherwise.
bool ParseTrialTest(const std::string& text, TrialTest* test);

enum class SensingPreset { kCamera, kExact };
const char* ToString(SensingPreset sensing);
bool ParseSensingPreset(const std::string& text, SensingPreset* sensing);
sim::SensingConfig MakeSensing(SensingPreset sensing);

// A fault to play through (docs/HARDENING.md), on top of the test preset:
//   none       the clean run
//   dropouts   30 % of the blocks missing from each frame
//   latency    frames delivered 150 ms after capture
//   noise      5 mm position noise per axis
//   rate-step  the turntable steps from 0.5 to 0.8 rad/s while blocks ride
//              it: at 10 s of a match (half-way, at 30 s, both arms have
//              cleared the table in every match: measured, a step there
//              changed nothing), at 1.5 s of an interception trial (mid-
//              approach: the grasp comes at 2 s typically)
//   knock      at 15 s the block riding the turntable farthest out is struck
//              off it (SimConfig::knock)
//   sweeper    the opponent sweeps the turntable (hostile_policies.h)
//   rammer     the opponent keeps driving into red's arm
// The sensing faults change whichever sensing the trial has; the two
// opponents replace the opponent (--opponent may not be given with them).
enum class Fault { kNone, kDropouts, kLatency, kNoise, kRateStep, kKnock, kSweeper, kRammer };
const char* ToString(Fault fault);
bool ParseFault(const std::string& text, Fault* fault);

struct TrialSettings {
  TrialTest test = TrialTest::kMatch;
  int trials = 50;
  std::uint64_t first_seed = 1;
  control::PolicyKind policy = control::PolicyKind::kOptimal;  // red
  // Blue: by default `seed` in a match and `none` otherwise.
  std::optional<control::PolicyKind> opponent;
  // By default exact, and drawn per trial for `intercept`.
  std::optional<SensingPreset> sensing;
  // Wall-clock limit of one trial: a trial still running then is killed
  // and recorded as timed out.
  double time_limit_s = 300.0;
  double intercept_time_s = 20.0;  // simulated time an interception trial may take
  Fault fault = Fault::kNone;
  // Team scripts (a match test only): the script of a kScript policy and of
  // a kScript opponent, how they run, and the directory each trial's script
  // logs go to (seed-S.red.log, seed-S.blue.log).
  std::string policy_script, opponent_script;
  team::Clock clock = team::Clock::kLockstep;
  std::string python{};              // empty: team::DefaultPython()
  std::string compat{};              // "2020" or empty (team::ScriptConfig::compat)
  double script_log_mb = 10.0;       // team::ScriptConfig::log_mb
  double script_memory_mb = 4096.0;  // team::ScriptConfig::memory_mb
  double script_timeout_s = 5.0;
  std::string script_log_dir;

  bool IsValid(std::string* why) const;
  control::PolicyKind Opponent() const;
  // As rows and settings.json name them: "optimal", "script:PATH", ...
  std::string PolicyName() const;
  std::string OpponentName() const;
};

// The interception sweep's draw for one seed.
struct InterceptCase {
  double rate_rad_per_s = 0.0;
  double radius_m = 0.0;
  double phase_rad = 0.0;  // the block's angle about the table's centre at t = 0
  double yaw_rad = 0.0;
  SensingPreset sensing = SensingPreset::kExact;
};

// The fault's changes to a trial's world and sensing; the rate step comes at
// `rate_step_s` of match time (kRateStepInMatchS, kRateStepInInterceptS).
inline constexpr double kRateStepInMatchS = 10.0;
inline constexpr double kRateStepInInterceptS = 1.5;
void ApplyFault(Fault fault, double rate_step_s, sim::SensingConfig* sensing,
                sim::TurntableConfig* turntable, sim::KnockConfig* knock);

InterceptCase DrawInterceptCase(std::uint64_t seed, std::optional<SensingPreset> fixed_sensing);

}  // namespace lynxstack::trials
