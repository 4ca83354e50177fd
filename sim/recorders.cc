#include "lynxstack/sim/recorders.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "lynxstack/core/course_world.h"

namespace lynxstack::sim {
namespace {

using json = nlohmann::ordered_json;

// Rounded to a micrometre and 1e-7 (about 0.01 mrad) so that a replay stays
// small: every value is printed with the fewest digits that round-trip.
double Round(double v, double unit) { return std::round(v / unit) * unit; }

json PoseArray(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.linear());
  if (q.w() < 0) q.coeffs() *= -1.0;
  const Eigen::Vector3d p = X.translation();
  const double um = 1e-6, uq = 1e-7;
  return json::array({Round(p.x(), um), Round(p.y(), um), Round(p.z(), um), Round(q.w(), uq),
                      Round(q.x(), uq), Round(q.y(), uq), Round(q.z(), uq)});
}

json Vector(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

void Check(const std::ostream& out, const std::string& path) {
  if (!out)
    throw std::runtime_error((path.empty() ? "the replay in memory" : path) + ": write failed");
}

json JointsArray(const JointVector& q) {
  json a = json::array();
  for (int i = 0; i < kNumArmJoints; ++i) a.push_back(Round(q[i], 1e-7));
  return a;
}

json BeliefJson(const ReplayBelief& b) {
  json j = json::object();
  if (b.omega_rad_per_s) j["omega"] = Round(*b.omega_rad_per_s, 1e-6);
  if (b.omega_std_rad_per_s) j["omega_std"] = Round(*b.omega_std_rad_per_s, 1e-6);
  if (b.grasp_W) {
    j["grasp"] = {Round(b.grasp_W->x(), 1e-6), Round(b.grasp_W->y(), 1e-6),
                  Round(b.grasp_W->z(), 1e-6)};
  }
  return j;
}

// The header line: the world's description, its bodies and their boxes.
json Header(const CourseSim& sim) {
  const SimConfig& c = sim.config();
  json header;
  header["format"] = "lynxstack-replay";
  header["version"] = ReplayWriter::kVersion;
  header["units"] = "m";
  header["seed"] = c.seed;
  header["control_period_s"] = c.control_period_s;
  header["match_duration_s"] = c.match_duration_s;
  header["sensing"] = c.sensing.name;
  header["pose_layout"] = "x y z qw qx qy qz";
  json bodies = json::array();
  for (const BodyPose& b : sim.BodyPoses()) {
    bodies.push_back({{"name", b.name}, {"box_half_extents", Vector(b.box_half_extents_m)}});
  }
  header["bodies"] = bodies;
  json platforms = json::array();
  for (const Platform& p : CoursePlatforms()) {
    platforms.push_back(
        {{"kind", ToString(p.kind)},
         {"team", ToString(p.team)},
         {"top_center", Vector(p.top_center_W)},
         {"size", {course::kPlatformSizeM, course::kPlatformSizeM, course::kPlatformThicknessM}}});
  }
  header["platforms"] = platforms;
  header["turntable"] = {{"center", {0.0, 0.0}},
                         {"radius", course::kTurntableRadiusM},
                         {"top_z", course::kTurntableTopZM}};
  header["robot_bases"] = {{"red", PoseArray(X_WBase(Team::kRed))},
                           {"blue", PoseArray(X_WBase(Team::kBlue))}};
  return header;
}

std::string SkillsLine(Team team, const std::string& policy,
                       const std::vector<ReplaySkill>& skills) {
  json list = json::array();
  for (const ReplaySkill& k : skills) {
    json j = {
        {"t_start", k.t_start_s}, {"t_end", k.t_end_s}, {"skill", k.skill}, {"ok", k.succeeded}};
    if (!k.target.empty()) j["target"] = k.target;
    if (!k.failure.empty()) j["failure"] = k.failure;
    list.push_back(j);
  }
  return json{{"skills", {{"team", ToString(team)}, {"policy", policy}, {"list", list}}}}.dump() +
         "\n";
}

std::string FinalLine(const CourseSim& sim) {
  const MatchScore score = sim.Score();
  return json{{"final",
               {{"t", sim.time_s()},
                {"red_score", score.red.score},
                {"blue_score", score.blue.score},
                {"winner", ToString(score.winner)}}}}
             .dump() +
         "\n";
}

}  // namespace

ReplayWriter::ReplayWriter(const std::string& path, const CourseSim& sim)
    : path_(path), out_(std::make_unique<std::ofstream>(path, std::ios::binary)) {
  if (!*out_) throw std::runtime_error(path + ": cannot open for writing");
  *out_ << Header(sim).dump() << "\n";
  Check(*out_, path_);
}

ReplayWriter::ReplayWriter(const CourseSim& sim) : out_(std::make_unique<std::ostringstream>()) {
  *out_ << Header(sim).dump() << "\n";
}

std::string ReplayWriter::EventLines(const CourseSim& sim, std::size_t* written) const {
  std::string text;
  const std::vector<SimEvent>& events = sim.events();
  for (; *written < events.size(); ++*written) {
    const SimEvent& e = events[*written];
    json line = {{"t", e.t_s}, {"event", ToString(e.kind)}};
    if (!e.arm.empty()) line["arm"] = e.arm;
    if (!e.block.empty()) line["block"] = e.block;
    text += line.dump() + "\n";
  }
  return text;
}

void ReplayWriter::WriteFrame(const CourseSim& sim, const ReplayBeliefs* beliefs) {
  *out_ << EventLines(sim, &events_written_);
  json poses = json::array();
  for (const BodyPose& b : sim.BodyPoses()) poses.push_back(PoseArray(b.X_W));
  json arms = json::object();
  for (Team team : {Team::kRed, Team::kBlue}) {
    const JointCommand& c = sim.command(team);
    arms[ToString(team)] = {{"q", JointsArray(sim.TrueArmState(team).q)},
                            {"q_ref", JointsArray(c.q_ref)},
                            {"gripper_ref_mm", Round(c.gripper_mm, 1e-6)}};
  }
  json frame = {{"t", sim.time_s()},
                {"turntable_angle", sim.TurntableAngle()},
                {"gripper_mm",
                 {{"red", sim.TrueArmState(Team::kRed).gripper_mm},
                  {"blue", sim.TrueArmState(Team::kBlue).gripper_mm}}},
                {"poses", poses},
                {"arms", arms}};
  if (beliefs != nullptr && !(beliefs->red.empty() && beliefs->blue.empty())) {
    json b = json::object();
    if (!beliefs->red.empty()) b["red"] = BeliefJson(beliefs->red);
    if (!beliefs->blue.empty()) b["blue"] = BeliefJson(beliefs->blue);
    frame["belief"] = b;
  }
  *out_ << frame.dump() << "\n";
  Check(*out_, path_);
}

void ReplayWriter::WriteSkills(Team team, const std::string& policy,
                               const std::vector<ReplaySkill>& skills) {
  *out_ << SkillsLine(team, policy, skills);
  Check(*out_, path_);
}

void ReplayWriter::Finish(const CourseSim& sim) {
  *out_ << EventLines(sim, &events_written_) << FinalLine(sim);
  out_->flush();
  Check(*out_, path_);
}

void ReplayWriter::SaveAs(const std::string& path, const CourseSim& sim, const TeamSkills& red,
                          const TeamSkills& blue) const {
  const auto* memory = dynamic_cast<const std::ostringstream*>(out_.get());
  if (memory == nullptr)
    throw std::logic_error("ReplayWriter::SaveAs: the replay is not in memory");
  std::ofstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open for writing");
  std::size_t written = events_written_;
  file << memory->str() << SkillsLine(Team::kRed, red.policy, red.skills)
       << SkillsLine(Team::kBlue, blue.policy, blue.skills) << EventLines(sim, &written)
       << FinalLine(sim);
  file.flush();
  Check(file, path);
}

namespace {

std::vector<std::string> ConfigComments(const SimConfig& c) {
  char line[512];
  std::vector<std::string> out = {
      "lynxstack sensing log v1 (written by lynxstack::sim::SensingLogWriter)",
      "seed=" + std::to_string(c.seed)};
  std::snprintf(line, sizeof line,
                "sensing=%s rate_hz=%.9g latency_s=%.9g position_noise_m=%.9g "
                "yaw_noise_rad=%.9g dropout_probability=%.9g",
                c.sensing.name.c_str(), c.sensing.rate_hz, c.sensing.latency_s,
                c.sensing.position_noise_m, c.sensing.yaw_noise_rad, c.sensing.dropout_probability);
  out.push_back(line);
  std::snprintf(line, sizeof line, "true_turntable_rate_rad_per_s=%.17g",
                c.turntable.rate_rad_per_s);
  out.push_back(line);
  std::snprintf(line, sizeof line, "true_turntable_drift_rad_per_s2=%.17g",
                c.turntable.drift_rad_per_s2);
  out.push_back(line);
  out.push_back("true_turntable_center_m=0,0");
  std::snprintf(line, sizeof line, "true_turntable_top_z_m=%.9g", course::kTurntableTopZM);
  out.push_back(line);
  if (std::isfinite(c.turntable.step_time_s)) {
    std::snprintf(line, sizeof line, "true_turntable_step=%.17g s to %.17g rad/s (world clock)",
                  c.turntable.step_time_s, c.turntable.step_rate_rad_per_s);
    out.push_back(line);
  }
  std::snprintf(line, sizeof line, "t is the match clock; the world clock is t + %.9g s",
                c.settle_time_s);
  out.push_back(line);
  return out;
}

}  // namespace

SensingLogWriter::SensingLogWriter(const std::string& path, const SimConfig& c)
    : SensingLogWriter(path, ConfigComments(c)) {}

SensingLogWriter::SensingLogWriter(const std::string& path,
                                   const std::vector<std::string>& comment_lines)
    : path_(path), out_(path, std::ios::binary) {
  if (!out_) throw std::runtime_error(path + ": cannot open for writing");
  for (const std::string& line : comment_lines) out_ << "# " << line << "\n";
  out_ << "t,name,x,y,z,qw,qx,qy,qz\n";
  Check(out_, path_);
}

void SensingLogWriter::Write(const std::vector<BlockSample>& samples) {
  char line[256];
  for (const BlockSample& s : samples) {
    Eigen::Quaterniond q(s.X_WB.linear());
    if (q.w() < 0) q.coeffs() *= -1.0;
    const Eigen::Vector3d p = s.X_WB.translation();
    std::snprintf(line, sizeof line, "%.6f,%s,%.9f,%.9f,%.9f,%.12f,%.12f,%.12f,%.12f\n",
                  s.capture_time_s, s.name.c_str(), p.x(), p.y(), p.z(), q.w(), q.x(), q.y(),
                  q.z());
    out_ << line;
  }
  Check(out_, path_);
}

}  // namespace lynxstack::sim
