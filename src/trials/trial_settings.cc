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

bool TrialSettings::IsValid(std::string* why) const {
  FieldCheck check(why);
  check.AtLeast("trials", trials, 1)
      .AtMost("trials", trials, 1000000)
      .Greater("time_limit_s", time_limit_s, 0.0)
      .AtMost("time_limit_s", time_limit_s, 86400.0)
      .Greater("intercept_time_s", intercept_time_s, 1.0)
      .AtMost("intercept_time_s", intercept_time_s, 600.0)
      .That(policy != control::PolicyKind::kNone,
            "policy = none: a trial needs a policy that plays");
  return check.ok();
}

control::PolicyKind TrialSettings::Opponent() const {
  if (opponent) return *opponent;
  return test == TrialTest::kMatch ? control::PolicyKind::kSeed : control::PolicyKind::kNone;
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
