// The sensing log reader and, behind it, the offline fit that `lynxstack
// calibrate` runs on what it read. The reader throws SensingLogError or
// gives finite samples with unit quaternions, each block's times strictly
// increasing; the fit never throws, and an ok fit is finite.

#include <cmath>
#include <map>

#include "fuzz_check.h"
#include "lynxstack/estimators/sensing_log.h"
#include "lynxstack/estimators/turntable_fit.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lynxstack;
  using fuzz::Check;
  estimators::SensingLog log;
  try {
    log = estimators::ParseSensingLog(fuzz::Text(data, size), "fuzz.csv");
  } catch (const estimators::SensingLogError&) {
    return 0;
  }
  std::map<std::string, double> last_t;
  for (const BlockSample& s : log.samples) {
    Check(!s.name.empty(), "a sample without a name");
    Check(std::isfinite(s.capture_time_s), "a non-finite time");
    Check(s.X_WB.matrix().allFinite(), "a non-finite pose");
    const Eigen::Matrix3d R = s.X_WB.linear();
    Check((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9, "not a rotation");
    const auto it = last_t.find(s.name);
    Check(it == last_t.end() || s.capture_time_s > it->second, "time not increasing");
    last_t[s.name] = s.capture_time_s;
  }
  // The fit is an optimisation: keep the fuzzer's inputs small enough for
  // thousands of runs a second.
  if (log.samples.size() > 400) return 0;
  const estimators::TurntableFitResult fit = estimators::FitTurntable(log.samples, {});
  if (fit.ok()) {
    Check(std::isfinite(fit.estimate.omega_rad_per_s), "ok fit: non-finite rate");
    Check(fit.estimate.center_m.allFinite(), "ok fit: non-finite centre");
    Check(std::isfinite(fit.estimate.height_m), "ok fit: non-finite height");
    Check(fit.omega_std_rad_per_s >= 0.0, "ok fit: rate std NaN or negative");
  }
  return 0;
}
