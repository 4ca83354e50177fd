#include "lynxstack/trials/trial_settings.h"

#include <cmath>

#include "lynxstack/core/field_check.h"
#include "lynxstack/core/random_stream.h"

namespace lynxstack::trials {

const char* ToString(TrialTest test) {
  switch (test) {
    case TrialTest::kStatic:
      return "static";
    case TrialTest::kDynamic:
      return "dynamic";
    case TrialTest::kUntimed:
      return "untimed";
    case TrialTest::kMatch:
      return "match";
    case TrialTest::kIntercept:
      return "intercept";
  }
  return "?";
}

bool ParseTrialTest(const std::string& text, TrialTest* test) {
  for (const TrialTest t : {TrialTest::kStatic, TrialTest::kDynamic, TrialTest::kUntimed,
                            TrialTest::kMatch, TrialTest::kIntercept}) {
    if (text == ToString(t)) {
      *test = t;
      return true;
    }
  }
  return false;
}

const char* ToString(SensingPreset sensing) {
  return sensing == SensingPreset::kCamera ? "camera" : "exact";
}

bool ParseSensingPreset(const std::string& text, SensingPreset* sensing) {
  if (text != "camera" && text != "exact") return false;
  *sensing = text == "camera" ? SensingPreset::kCamera : SensingPreset::kExact;
  return true;
}

sim::SensingConfig MakeSensing(SensingPreset sensing) {
  return sensing == SensingPreset::kCamera ? sim::SensingConfig::Camera()
                                           : sim::SensingConfig::Exact();
}

const char* ToString(Fault fault) {
  switch (fault) {
    case Fault::kNone:
      return "none";
    case Fault::kDropouts:
      return "dropouts";
    case Fault::kLatency:
      return "latency";
    case Fault::kNoise:
      return "noise";
    case Fault::kRateStep:
      return "rate-step";
    case Fault::kKnock:
      return "knock";
    case Fault::kSweeper:
      return "sweeper";
    case Fault::kRammer:
      return "rammer";
  }
  return "?";
}

bool ParseFault(const std::string& text, Fault* fault) {
  for (const Fault f : {Fault::kNone, Fault::kDropouts, Fault::kLatency, Fault::kNoise,
                        Fault::kRateStep, Fault::kKnock, Fault::kSweeper, Fault::kRammer}) {
    if (text == ToString(f)) {
      *fault = f;
      return true;
    }
  }
  return false;
}

void ApplyFault(Fault fault, double rate_step_s, sim::SensingConfig* sensing,
                sim::TurntableConfig* turntable, sim::KnockConfig* knock) {
  switch (fault) {
    case Fault::kDropouts:
      sensing->dropout_probability = 0.30;
      break;
    case Fault::kLatency:
      sensing->latency_s = 0.150;
      break;
    case Fault::kNoise:
      sensing->position_noise_m = 0.005;
      break;
    case Fault::kRateStep:
      // TurntableConfig's clock starts with the settling, before the match.
      turntable->rate_rad_per_s = 0.5;
      turntable->step_time_s = sim::SimConfig{}.settle_time_s + rate_step_s;
      turntable->step_rate_rad_per_s = 0.8;
      break;
    case Fault::kKnock:
      knock->t_s = 15.0;
      break;
    case Fault::kNone:
    case Fault::kSweeper:
    case Fault::kRammer:
      break;
  }
}

bool TrialSettings::IsValid(std::string* why) const {
  FieldCheck check(why);
  check.AtLeast("trials", trials, 1)
      .AtMost("trials", trials, 1000000)
      .Greater("time_limit_s", time_limit_s, 0.0)
      .AtMost("time_limit_s", time_limit_s, 86400.0)
      .Greater("intercept_time_s", intercept_time_s, 1.0)
      .AtMost("intercept_time_s", intercept_time_s, 600.0)
      .That(policy == control::PolicyKind::kOptimal || policy == control::PolicyKind::kSeed ||
                policy == control::PolicyKind::kScript,
            "policy: a trial needs a policy that plays (optimal, seed or a script)")
      .That((policy != control::PolicyKind::kScript &&
             opponent.value_or(control::PolicyKind::kNone) != control::PolicyKind::kScript) ||
                test == TrialTest::kMatch,
            "test: a script plays only in a match")
      .That((policy == control::PolicyKind::kScript) == !policy_script.empty(),
            "policy_script: a script policy's path, and only then")
      .That((Opponent() == control::PolicyKind::kScript) == !opponent_script.empty(),
            "opponent_script: a script opponent's path, and only then")
      .That((policy_script + opponent_script).find_first_of(",\"\n\r") == std::string::npos,
            "a script's path holds a comma, a quote or a line break (the rows cannot hold it)")
      .Greater("script_timeout_s", script_timeout_s, 0.0)
      .That(compat.empty() || compat == "2020", "compat: not empty or \"2020\"")
      .That(!(opponent && (fault == Fault::kSweeper || fault == Fault::kRammer)),
            "opponent: the sweeper and rammer faults are the opponent; give one or the other");
  return check.ok();
}

control::PolicyKind TrialSettings::Opponent() const {
  if (fault == Fault::kSweeper) return control::PolicyKind::kSweeper;
  if (fault == Fault::kRammer) return control::PolicyKind::kRammer;
  if (opponent) return *opponent;
  return test == TrialTest::kMatch ? control::PolicyKind::kSeed : control::PolicyKind::kNone;
}

std::string TrialSettings::PolicyName() const {
  return policy == control::PolicyKind::kScript ? "script:" + policy_script
                                                : control::ToString(policy);
}

std::string TrialSettings::OpponentName() const {
  return Opponent() == control::PolicyKind::kScript ? "script:" + opponent_script
                                                    : control::ToString(Opponent());
}

InterceptCase DrawInterceptCase(std::uint64_t seed, std::optional<SensingPreset> fixed_sensing) {
  // A stream of its own per seed (the world's randomiser draws from the
  // seed too; this one is offset so the two are unrelated).
  RandomStream rng(seed ^ 0x9e3779b97f4a7c15ULL);
  InterceptCase c;
  const double speed = rng.Uniform(0.3, 1.0);
  c.rate_rad_per_s = rng.Uniform01() < 0.5 ? -speed : speed;
  c.radius_m = rng.Uniform(0.010, 0.080);
  c.phase_rad = rng.Uniform(-M_PI, M_PI);
  c.yaw_rad = rng.Uniform(0.0, M_PI / 2);
  const SensingPreset drawn =
      rng.Uniform01() < 0.5 ? SensingPreset::kCamera : SensingPreset::kExact;
  c.sensing = fixed_sensing ? *fixed_sensing : drawn;
  return c;
}

}  // namespace lynxstack::trials
