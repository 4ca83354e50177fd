#include "trajectory_nlp.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lynxstack::ocp::internal {

SampleGrid SampleGrid::Uniform(int count, int samples_per_segment) {
  SampleGrid g;
  g.segments.resize(std::size_t(count));
  for (auto& segment : g.segments) {
    for (int k = 1; k < samples_per_segment; ++k)
      segment.push_back(double(k) / samples_per_segment);
  }
  return g;
}

SampleGrid SampleGrid::Merged(const SampleGrid& more) const {
  SampleGrid out = *this;
  out.segments.resize(std::max(segments.size(), more.segments.size()));
  for (std::size_t i = 0; i < more.segments.size(); ++i) {
    std::vector<double> a = out.segments[i];
    a.insert(a.end(), more.segments[i].begin(), more.segments[i].end());
    std::sort(a.begin(), a.end());
    out.segments[i].clear();
    for (const double v : a) {
      if (out.segments[i].empty() || v - out.segments[i].back() > 1e-12)
        out.segments[i].push_back(v);
    }
  }
  return out;
}

bool SampleGrid::empty() const { return points() == 0; }

int SampleGrid::points() const {
  int n = 0;
  for (const auto& s : segments) n += int(s.size());
  return n;
}

Kinematics::Kinematics(const LynxModel& model, const JointVector& q)
    : frames(ForwardKinematicsAllFrames(model, q)), J(GeometricJacobian(model, q)) {
  const Eigen::Isometry3d& X_BE = frames.X_BF[kNumArmJoints];
  p_E = X_BE.translation();
  x_E = X_BE.linear().col(0);
  z_E = X_BE.linear().col(2);
  e_r = frames.X_BF[1].linear().col(0);  // the arm plane's outward direction
  n = frames.X_BF[1].linear().col(2);    // its normal, the pitch axis
  o4 = frames.X_BF[4].translation();     // the wrist centre
}

Eigen::Matrix<double, 3, 5> Kinematics::PointJacobian(int k) const {
  // Joint i < k moves frame k's origin by z_i x (o_k - o_i); the later ones
  // do not move it.
  const Eigen::Vector3d o_k = frames.X_BF[std::size_t(k)].translation();
  Eigen::Matrix<double, 3, 5> W = Eigen::Matrix<double, 3, 5>::Zero();
  for (int i = 0; i < k; ++i) {
    W.col(i) = frames.X_BF[std::size_t(i)].linear().col(2).cross(
        o_k - frames.X_BF[std::size_t(i)].translation());
  }
  return W;
}

void FillSegmentRows(const SegmentSample& s, int q0_col, int v0_col, int q1_col, int v1_col,
                     int t_col, Mat5x* rows) {
  rows->setZero();
  for (int i = 0; i < 5; ++i) {
    if (q0_col >= 0) (*rows)(i, q0_col + i) = s.d_q0;
    if (v0_col >= 0) (*rows)(i, v0_col + i) = s.d_v0;
    if (q1_col >= 0) (*rows)(i, q1_col + i) = s.d_q1;
    if (v1_col >= 0) (*rows)(i, v1_col + i) = s.d_v1;
    if (t_col >= 0) (*rows)(i, t_col) = s.d_T[i];
  }
}

void JointSampleRows(const SegmentPoint& p, const SegmentColumns& c, int r, Eigen::VectorXd* g,
                     std::array<Mat5x, 3>* rows) {
  g->segment<5>(r) = p.q.value;
  g->segment<5>(r + 5) = p.qd.value;
  g->segment<5>(r + 10) = p.qdd.value;
  if (rows == nullptr) return;
  FillSegmentRows(p.q, c.q0, c.v0, c.q1, c.v1, c.t, &(*rows)[0]);
  FillSegmentRows(p.qd, c.q0, c.v0, c.q1, c.v1, c.t, &(*rows)[1]);
  FillSegmentRows(p.qdd, c.q0, c.v0, c.q1, c.v1, c.t, &(*rows)[2]);
}

bool HoldsEverywhere(const TrajectoryNlp& nlp, const Eigen::VectorXd& x, double tolerance,
                     double* violation) {
  Eigen::VectorXd lower, upper;
  nlp.VariableBounds(&lower, &upper);
  if (x.size() != lower.size() || !x.allFinite() || (lower - x).maxCoeff() > 0 ||
      (x - upper).maxCoeff() > 0)
    return false;
  Eigen::VectorXd g;
  nlp.Constraints(x, &g, nullptr);
  nlp.ConstraintBounds(&lower, &upper);
  if (!g.allFinite()) return false;
  const double excess = std::max({(lower - g).maxCoeff(), (g - upper).maxCoeff(), 0.0});
  if (violation) *violation = excess;
  return excess <= tolerance && nlp.Violations(x).empty();
}

SampledLimits::SampledLimits(const LynxModel& model, const TrajectorySettings& settings,
                             double fraction) {
  const double m = fraction * settings.limit_margin;
  const JointVector lo = model.lower_limits(), hi = model.upper_limits();
  q_lo = lo + 0.5 * m * (hi - lo);
  q_hi = hi - 0.5 * m * (hi - lo);
  v = (1.0 - m) * model.velocity_limits();
  a = (1.0 - m) * settings.acceleration_limits;
}

SampledLimits SampledLimits::Including(const JointVector& q, const JointVector& qd) const {
  SampledLimits wider = *this;
  wider.q_lo = q_lo.cwiseMin(q);
  wider.q_hi = q_hi.cwiseMax(q);
  wider.v = v.cwiseMax(qd.cwiseAbs());
  return wider;
}

bool SampledLimits::Hold(const SegmentPoint& p) const {
  return (p.q.value - q_hi).maxCoeff() <= 0 && (q_lo - p.q.value).maxCoeff() <= 0 &&
         (p.qd.value.cwiseAbs() - v).maxCoeff() <= 0 &&
         (p.qdd.value.cwiseAbs() - a).maxCoeff() <= 0;
}

void StateVariableBounds(const LynxModel& model, double t_min, double t_max, Eigen::VectorXd* lower,
                         Eigen::VectorXd* upper) {
  lower->resize(kNumVariables);
  upper->resize(kNumVariables);
  const JointVector lo = model.lower_limits(), hi = model.upper_limits(),
                    v = model.velocity_limits();
  for (const int base : {0, 10}) {
    lower->segment<5>(base) = lo;
    upper->segment<5>(base) = hi;
    lower->segment<5>(base + 5) = -v;
    upper->segment<5>(base + 5) = v;
  }
  (*lower)[kT] = t_min;
  (*upper)[kT] = t_max;
}

void SampledLimits::SetRowBounds(int r, Eigen::VectorXd* lower, Eigen::VectorXd* upper) const {
  lower->segment<5>(r) = q_lo;
  upper->segment<5>(r) = q_hi;
  lower->segment<5>(r + 5) = -v;
  upper->segment<5>(r + 5) = v;
  lower->segment<5>(r + 10) = -a;
  upper->segment<5>(r + 10) = a;
}

bool AnyRowNeeded(const std::vector<bool>* needed_rows, int first, int count) {
  if (needed_rows == nullptr) return true;
  for (int r = first; r < first + count; ++r) {
    if ((*needed_rows)[std::size_t(r)]) return true;
  }
  return false;
}

bool InGrid(const std::vector<double>& grid, double s) {
  return std::any_of(grid.begin(), grid.end(), [s](double g) { return std::abs(g - s) < 1e-9; });
}

void CorridorRows(const Eigen::Vector3d& e, const Eigen::Matrix<double, 3, kNumVariables>& de,
                  double radius_m, double* g, Eigen::Matrix<double, 2, kNumVariables>* dg_dx) {
  const double inv_r2 = 1.0 / (radius_m * radius_m);
  g[0] = e.head<2>().squaredNorm() * inv_r2;
  g[1] = e.z();
  if (dg_dx != nullptr) {
    dg_dx->row(0) = 2.0 * inv_r2 * e.head<2>().transpose() * de.topRows<2>();
    dg_dx->row(1) = de.row(2);
  }
}

void CorridorBounds(int r, Eigen::VectorXd* lower, Eigen::VectorXd* upper) {
  (*lower)[r] = -kNoBound;
  (*upper)[r] = 1.0;
  (*lower)[r + 1] = -0.001;
  (*upper)[r + 1] = kNoBound;
}

bool CorridorHolds(const Eigen::Vector3d& e, double radius_m) {
  return e.head<2>().norm() <= radius_m + 0.001 && e.z() >= -0.002;
}

void AddEffort(const QuinticSegment& segment, const SegmentColumns& c,
               const TrajectorySettings& settings, double* f, Eigen::VectorXd* gradient) {
  const int K = settings.check_samples_per_segment;
  const double w = settings.effort_weight;
  const double dt = segment.duration_s / K;
  Mat5x rows;
  for (int k = 1; k < K; ++k) {
    const SegmentPoint p = segment.At(double(k) / K);
    const double a2 = p.qdd.value.squaredNorm();
    *f += w * dt * a2;
    if (gradient == nullptr) continue;
    FillSegmentRows(p.qdd, c.q0, c.v0, c.q1, c.v1, c.t, &rows);
    *gradient += w * dt * 2.0 * (rows.transpose() * p.qdd.value);
    if (c.t >= 0) (*gradient)[c.t] += w * a2 / K;  // d(dt)/dT = 1 / K
  }
}

void GripperDownEqualities(const Kinematics& k, double psi, double* g,
                           Eigen::Matrix<double, 2, 5>* dg_dq) {
  const Eigen::Matrix<double, 3, 5> Jw = k.J.bottomRows<3>();
  const Eigen::Vector3d m(-std::sin(psi), std::cos(psi), 0.0);
  // A rotation about joint axis w_i turns z_E by w_i x z_E; e_r turns with
  // the base joint only, d e_r / d q1 = e_z x e_r, whose product with z_E
  // is z_E . n here.
  g[0] = k.z_E.dot(k.e_r);
  g[1] = k.x_E.dot(m);
  for (int i = 0; i < 5; ++i) {
    (*dg_dq)(0, i) = Jw.col(i).cross(k.z_E).dot(k.e_r) + (i == 0 ? k.z_E.dot(k.n) : 0.0);
    (*dg_dq)(1, i) = Jw.col(i).cross(k.x_E).dot(m);
  }
}

double PadOffsetM(const GripperModel& gripper, double gripper_mm) {
  return std::clamp(gripper.HalfOpeningM(gripper_mm), 0.0, gripper.open_half_width_m) +
         0.5 * gripper.finger_thickness_m;
}

namespace {

// Where each clearance point is: in E at an offset (z_E the approach axis,
// x_E across the fingers), or at DH frame 4's origin (the wrist centre),
// midway from it to frame 2's (the forearm's middle), or at frame 2's (the
// elbow). The pads' centres at x = +/-pad_x (25.5 mm fully open), spanning
// z_E from +5 to -35 mm, 16 mm wide along y_E, 5 mm thick: two spheres of
// 12 mm each, at -5 and -25 mm. The palm, 60 x 24 x 10 mm at z_E = -37 mm:
// two spheres of 16 mm at x = +/-15 mm. The links' spheres 20 mm (their
// boxes' half thickness, rounded up).
enum class PointAt { kE, kWrist, kForearm, kElbow };
struct PointPlace {
  PointAt at;
  Eigen::Vector3d o_E;
  double radius_m;
};
std::array<PointPlace, kClearancePoints> PointPlaces(double pad_x_m) {
  constexpr double kPadRadius = 0.012, kPalmRadius = 0.016, kLinkRadius = 0.02;
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  return {PointPlace{PointAt::kE, {pad_x_m, 0, -0.005}, kPadRadius},
          {PointAt::kE, {pad_x_m, 0, -0.025}, kPadRadius},
          {PointAt::kE, {-pad_x_m, 0, -0.005}, kPadRadius},
          {PointAt::kE, {-pad_x_m, 0, -0.025}, kPadRadius},
          {PointAt::kE, {0.015, 0, -0.037}, kPalmRadius},
          {PointAt::kE, {-0.015, 0, -0.037}, kPalmRadius},
          {PointAt::kWrist, none, kLinkRadius},
          {PointAt::kForearm, none, kLinkRadius},
          {PointAt::kElbow, none, kLinkRadius}};
}

}  // namespace

std::array<ClearancePoint, kClearancePoints> ClearancePoints(const Kinematics& k, double pad_x_m) {
  const Eigen::Matrix3d& R = k.frames.X_BF[kNumArmJoints].linear();
  const Eigen::Matrix<double, 3, 5> J_v = k.J.topRows<3>(), J_w = k.J.bottomRows<3>();
  const Eigen::Matrix<double, 3, 5> J_4 = k.PointJacobian(4), J_2 = k.PointJacobian(2);
  const Eigen::Vector3d o2 = k.frames.X_BF[2].translation();
  std::array<ClearancePoint, kClearancePoints> out;
  const std::array<PointPlace, kClearancePoints> places = PointPlaces(pad_x_m);
  for (std::size_t i = 0; i < places.size(); ++i) {
    const PointPlace& place = places[i];
    switch (place.at) {
      case PointAt::kE: {
        const Eigen::Vector3d r = R * place.o_E;
        Eigen::Matrix<double, 3, 5> J;
        for (int c = 0; c < 5; ++c) J.col(c) = J_v.col(c) + J_w.col(c).cross(r);
        out[i] = {k.p_E + r, J, place.radius_m};
        break;
      }
      case PointAt::kWrist:
        out[i] = {k.o4, J_4, place.radius_m};
        break;
      case PointAt::kForearm:
        out[i] = {0.5 * (k.o4 + o2), 0.5 * (J_4 + J_2), place.radius_m};
        break;
      case PointAt::kElbow:
        out[i] = {o2, J_2, place.radius_m};
        break;
    }
  }
  return out;
}

std::array<ClearanceSphere, kClearancePoints> ClearanceSpheres(const LynxFramePoses& frames,
                                                               double pad_x_m) {
  const Eigen::Isometry3d& X_BE = frames.X_BF[kNumArmJoints];
  const Eigen::Vector3d o4 = frames.X_BF[4].translation(), o2 = frames.X_BF[2].translation();
  std::array<ClearanceSphere, kClearancePoints> out;
  const std::array<PointPlace, kClearancePoints> places = PointPlaces(pad_x_m);
  for (std::size_t i = 0; i < places.size(); ++i) {
    const PointPlace& place = places[i];
    const Eigen::Vector3d p = place.at == PointAt::kE         ? Eigen::Vector3d(X_BE * place.o_E)
                              : place.at == PointAt::kWrist   ? o4
                              : place.at == PointAt::kForearm ? Eigen::Vector3d(0.5 * (o4 + o2))
                                                              : o2;
    out[i] = {p, place.radius_m};
  }
  return out;
}

void OccupancyRows(const Kinematics& k, double pad_x_m, double t_s, const ArmOccupancy& occupancy,
                   double* g, const Mat5x* Q, const Eigen::Matrix<double, 1, kNumVariables>* dt_dx,
                   Eigen::Matrix<double, kClearancePoints, kNumVariables>* rows) {
  const std::array<ClearancePoint, kClearancePoints> points = ClearancePoints(k, pad_x_m);
  thread_local std::vector<Capsule> capsules, rates;
  occupancy.AllAt(t_s, &capsules, &rates);
  for (int i = 0; i < kClearancePoints; ++i) {
    const ClearancePoint& c = points[std::size_t(i)];
    Eigen::Vector3d d_dp;
    double d_dt = 0.0;
    g[i] = SoftClearance(capsules, rates, c.p, &d_dp, &d_dt) - c.radius_m;
    if (rows == nullptr) continue;
    rows->row(i) = d_dp.transpose() * c.dp_dq * (*Q) + d_dt * (*dt_dx);
  }
}

bool OccupancyHolds(const Kinematics& k, double pad_x_m, double t_s, const ArmOccupancy& occupancy,
                    double bound_m) {
  double g[kClearancePoints];
  OccupancyRows(k, pad_x_m, t_s, occupancy, g);
  return *std::min_element(g, g + kClearancePoints) >= bound_m;
}

double ClearanceBound(const LynxModel& model, double pad_x_m, const JointVector& q0, double t0_s,
                      const ArmOccupancy& occupancy, const TrajectorySettings& settings) {
  double g[kClearancePoints];
  OccupancyRows(Kinematics(model, q0), pad_x_m, t0_s, occupancy, g);
  return std::min(settings.other_arm_clearance_m,
                  *std::min_element(g, g + kClearancePoints) - 0.002);
}

double FirstOccupancyContact(const LynxModel& model, double gripper_mm,
                             const ArmOccupancy* occupancy, double t_begin_s, double t_end_s,
                             const std::function<void(double, JointVector*)>& sample) {
  if (occupancy == nullptr) return std::numeric_limits<double>::infinity();
  return FirstArmContactS(
      model, *occupancy, t_begin_s, t_end_s,
      [&sample](double t) {
        JointVector q;
        sample(t, &q);
        return q;
      },
      0.0, gripper_mm);
}

}  // namespace lynxstack::ocp::internal

namespace lynxstack::ocp {

double ArmClearanceM(const LynxModel& model, const ArmOccupancy& occupancy, const JointVector& q,
                     double t_s, double gripper_mm) {
  // Positions only; each capsule at t once.
  thread_local std::vector<Capsule> capsules, rates;
  occupancy.AllAt(t_s, &capsules, &rates);
  double least = std::numeric_limits<double>::infinity();
  const double pad_x = internal::PadOffsetM(model.gripper, gripper_mm);
  for (const internal::ClearanceSphere& c :
       internal::ClearanceSpheres(ForwardKinematicsAllFrames(model, q), pad_x)) {
    for (const Capsule& capsule : capsules)
      least = std::min(least, CapsuleDistance(capsule, {}, c.p) - c.radius_m);
  }
  return least;
}

double FirstArmContactS(const LynxModel& model, const ArmOccupancy& occupancy, double t_begin_s,
                        double t_end_s, const std::function<JointVector(double)>& q_at,
                        double margin_m, double gripper_mm) {
  if (occupancy.empty()) return std::numeric_limits<double>::infinity();
  // A start nearer than the margin: the bar is 2 mm nearer than it (as the
  // planners' rows, ClearanceBound).
  const double bar = std::min(
      margin_m, ArmClearanceM(model, occupancy, q_at(t_begin_s), t_begin_s, gripper_mm) - 0.002);
  const int n = int(std::ceil((t_end_s - t_begin_s) / 0.005));
  for (int k = 0; k <= n; ++k) {
    const double t = std::min(t_end_s, t_begin_s + 0.005 * k);
    if (ArmClearanceM(model, occupancy, q_at(t), t, gripper_mm) < bar) return t;
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace lynxstack::ocp
