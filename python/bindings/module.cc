// _lynxstack: the compiled part of the `lynxstack` Python package. Each
// function calls the library as the command does (api/: the same requests,
// checks and results) and returns the command's JSON result as Python
// objects; the package's Python modules (lynxstack/_*.py) give them their
// Python face (numpy arrays, paths, docstrings). Bad input raises ValueError with the
// command's one-line message; nothing here aborts the interpreter. Calls
// from several threads run one at a time (calls.h: the solvers' lock).

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "calls.h"
#include "lynxstack/api/bench_match_json.h"
#include "lynxstack/api/calibrate.h"
#include "lynxstack/api/json.h"
#include "lynxstack/api/match_json.h"
#include "lynxstack/api/match_request.h"
#include "lynxstack/api/tournament.h"
#include "lynxstack/api/trials_batch.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/core/state_file.h"
#include "lynxstack/estimators/sensing_log.h"
#include "lynxstack/match/match.h"
#include "lynxstack/match/match_series.h"
#include "simulator.h"

namespace lynxstack::python {
namespace {

using Matrix4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

// `lynxstack kin fk Q`: the end effector's pose in the base frame.
Matrix4 Fk(const JointVector& q) {
  if (!q.allFinite()) throw py::value_error("fk: joint positions must be finite");
  return EndEffectorPose(LynxModel::Al5d(), q).matrix();
}

// `lynxstack kin ik`: every solution within the joint limits, nearest to
// q_reference (q = 0 by default) first, and whether the orientation was
// matched.
py::tuple Ik(const Matrix4& T, const std::optional<JointVector>& q_reference) {
  if (!T.allFinite()) throw py::value_error("ik: the pose must be finite");
  if ((T.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    throw py::value_error("ik: the pose's last row must be [0, 0, 0, 1]");
  }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.matrix() = T;
  IkOptions options;
  options.rotation_tolerance = 1e-4;  // as the command: rotations printed to 4+ digits
  if (q_reference) {
    if (!q_reference->allFinite()) throw py::value_error("ik: q_reference must be finite");
    options.q_reference = *q_reference;
  }
  const IkResult result = SolveIk(LynxModel::Al5d(), X, options);
  if (result.status == IkStatus::kInvalidInput) {
    throw py::value_error("ik: " + result.message +
                          " (R must be orthonormal to 1e-4 with det +1, all values finite)");
  }
  Eigen::Matrix<double, Eigen::Dynamic, kNumArmJoints, Eigen::RowMajor> q(
      Eigen::Index(result.solutions.size()), kNumArmJoints);
  for (std::size_t i = 0; i < result.solutions.size(); ++i) {
    q.row(Eigen::Index(i)) = result.solutions[i].transpose();
  }
  const bool exact = result.orientation_error_rad <= options.exact_tolerance_rad;
  return py::make_tuple(q, exact);
}

// `lynxstack score STATE.json --json`, from the state file's text.
py::object Score(const std::string& text, const std::string& source, const std::string& rule) {
  if (rule != "code" && rule != "supported") {
    throw py::value_error("score: rule must be 'code' or 'supported', not '" + rule + "'");
  }
  std::vector<BlockState> blocks;
  try {
    blocks = ParseStateJson(text, source);
  } catch (const StateFileError& e) {
    throw py::value_error(std::string("score: ") + e.what());
  }
  RefereeOptions options;
  options.rule = rule == "supported" ? ScoringRule::kSupported : ScoringRule::kCode;
  return ToPython(api::MatchScoreToJson(ScoreMatch(blocks, options)));
}

// The course's fixed geometry (world frame W, m): what a controller needs
// to aim, as core/course_world.h has it.
py::dict Course() {
  py::dict d;
  py::dict bases;
  for (Team t : {Team::kRed, Team::kBlue}) bases[ToString(t)] = Matrix4(X_WBase(t).matrix());
  d["robot_bases"] = bases;
  py::list platforms;
  for (const Platform& p : CoursePlatforms()) {
    py::dict q;
    q["kind"] = ToString(p.kind);
    q["team"] = ToString(p.team);
    q["top_center"] = Eigen::Vector3d(p.top_center_W);
    q["size"] = Eigen::Vector3d(course::kPlatformSizeM, course::kPlatformSizeM,
                                course::kPlatformThicknessM);
    platforms.append(q);
  }
  d["platforms"] = platforms;
  py::dict turntable;
  turntable["center"] = Eigen::Vector2d(0, 0);
  turntable["radius"] = course::kTurntableRadiusM;
  turntable["top_z"] = course::kTurntableTopZM;
  turntable["nominal_rate_rad_per_s"] = course::kTurntableNominalRateRadPerS;
  d["turntable"] = turntable;
  d["block_edge"] = course::kBlockEdgeM;
  d["control_period_s"] = kControlPeriodS;
  return d;
}

api::ScriptSettings ScriptSettingsOf(const std::optional<std::string>& clock,
                                     const std::string& default_clock, const std::string& python,
                                     const std::string& compat, double script_timeout_s,
                                     double log_mb, double memory_mb) {
  const api::ScriptSettings s{
      clock.value_or(default_clock), python, compat, script_timeout_s, log_mb, memory_mb};
  api::CheckScriptSettings(s);
  return s;
}

// `lynxstack match ... --json`.
py::object Match(const std::string& red, const std::optional<std::string>& blue, std::uint64_t seed,
                 double duration_s, const std::string& sensing, const std::string& fault,
                 const std::string& replay, const std::optional<std::string>& clock,
                 const std::string& python, const std::string& compat, double script_timeout_s,
                 double script_log_mb, double script_memory_mb) {
  api::MatchRequest r;
  r.red = red;
  r.blue = blue.value_or("seed");
  r.blue_given = blue.has_value();
  r.seed = seed;
  r.duration_s = duration_s;
  r.sensing = sensing;
  r.fault = fault;
  r.replay = replay;
  r.script = ScriptSettingsOf(clock, "realtime", python, compat, script_timeout_s, script_log_mb,
                              script_memory_mb);
  const match::MatchOptions options = api::MatchOptionsFor(r);
  const match::MatchResult result = Interruptible([&] { return match::PlayMatch(options); });
  return ToPython(api::MatchResultToJson(
      result, {r.seed, r.duration_s, options.sensing.name, r.fault, options.clock}));
}

// `lynxstack bench match ... --json [--per-match]`.
py::object BenchMatch(const std::string& red, const std::string& blue, std::uint64_t first,
                      std::uint64_t last, double duration_s, const std::string& sensing,
                      const std::string& blocks, bool per_match, bool vs_idle,
                      int tracker_solve_every, const std::optional<std::string>& clock,
                      const std::string& python, const std::string& compat, double script_timeout_s,
                      double script_log_mb, double script_memory_mb) {
  api::BenchMatchRequest r;
  r.red = red;
  r.blue = blue;
  r.first = first;
  r.last = last;
  r.duration_s = duration_s;
  r.sensing = sensing;
  r.blocks = blocks;
  r.per_match = per_match;
  r.vs_idle = vs_idle;
  r.tracker_solve_every = tracker_solve_every;
  r.script = ScriptSettingsOf(clock, "lockstep", python, compat, script_timeout_s, script_log_mb,
                              script_memory_mb);
  const match::MatchOptions options = api::BenchMatchOptions(r);
  const std::vector<match::MatchSummary> summaries =
      Interruptible([&] { return match::PlayMatches(options, r.first, r.last, r.vs_idle); });
  return ToPython(api::BenchMatchToJson(summaries, r));
}

// `lynxstack trials ... --out DIR --json`: the summary (DIR has the rows).
py::object Trials(const std::string& test, int trials, std::uint64_t seed,
                  const std::string& policy, const std::string& opponent,
                  const std::string& sensing, const std::string& fault, int jobs,
                  double time_limit_s, const std::string& out, const std::string& shard,
                  const std::optional<std::string>& clock, const std::string& python,
                  const std::string& compat, double script_timeout_s, double script_log_mb,
                  double script_memory_mb) {
  api::TrialsRequest r;
  r.test = test;
  r.trials = trials;
  r.seed = seed;
  r.policy = policy;
  r.opponent = opponent;
  r.sensing = sensing;
  r.fault = fault;
  r.jobs = jobs;
  r.time_limit_s = time_limit_s;
  r.out = out;
  r.shard = shard;
  r.script = ScriptSettingsOf(clock, "lockstep", python, compat, script_timeout_s, script_log_mb,
                              script_memory_mb);
  const api::TrialsBatch batch = api::CheckTrialsRequest(r);
  const api::TrialsResult result = Interruptible([&] { return api::RunTrials(r, batch, stderr); });
  return ToPython(result.json);
}

// `lynxstack tournament ... --out DIR --json`: the standings (DIR has the games).
py::object Tournament(const std::vector<std::string>& entrants, std::uint64_t first,
                      std::uint64_t last, const std::string& out, const std::string& sensing,
                      double duration_s, int jobs, const std::string& shard, bool replays,
                      double time_limit_s, const std::string& python, const std::string& compat,
                      double script_timeout_s, double script_log_mb, double script_memory_mb) {
  api::TournamentRequest r;
  r.entrants = entrants;
  r.first_seed = first;
  r.last_seed = last;
  r.out = out;
  r.sensing = sensing;
  r.duration_s = duration_s;
  r.jobs = jobs;
  r.shard = shard;
  r.replays = replays;
  r.time_limit_s = time_limit_s;
  r.script = ScriptSettingsOf(std::nullopt, "lockstep", python, compat, script_timeout_s,
                              script_log_mb, script_memory_mb);
  const api::TournamentPlan plan = api::CheckTournamentRequest(r);
  const api::TournamentResult result =
      Interruptible([&] { return api::RunTournament(r, plan, stderr); });
  return ToPython(result.json);
}

// `lynxstack calibrate ... --json`, on a sensing log read by `read`
// (from a file or from arrays). A fit that fails raises RuntimeError, as
// the command exits 1 on it.
template <typename Read>
py::object Calibrate(const std::string& source, const api::CalibrateSettings& settings, Read read) {
  const estimators::TurntableFitOptions options = api::FitOptions(settings);
  estimators::SensingLog log;
  try {
    log = read(api::LengthScale(settings.units));
  } catch (const estimators::SensingLogError& e) {
    throw api::BadRequest(std::string("calibrate: ") + e.what());
  }
  const estimators::TurntableFitResult fit =
      WithSolvers([&] { return estimators::FitTurntable(log.samples, options); });
  if (!fit.ok()) {
    throw std::runtime_error("calibrate: " + source + ": " + estimators::ToString(fit.status) +
                             ": " + fit.message);
  }
  return ToPython(api::FitToJson(fit, options, log.warnings, log.comments));
}

api::CalibrateSettings CalibrateSettingsOf(const std::string& units,
                                           const std::optional<Eigen::Vector2d>& fix_center,
                                           double sigma_pos_m, double sigma_yaw_deg, bool no_yaw,
                                           bool trust_sigmas) {
  return {units, fix_center, sigma_pos_m, sigma_yaw_deg, no_yaw, trust_sigmas};
}

using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using Quaternions = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;

void BindCalibrate(py::module_& m) {
  m.def(
      "calibrate_log",
      [](const std::string& path, const std::string& units,
         const std::optional<Eigen::Vector2d>& fix_center, double sigma_pos_m, double sigma_yaw_deg,
         bool no_yaw, bool trust_sigmas) {
        return Calibrate(path,
                         CalibrateSettingsOf(units, fix_center, sigma_pos_m, sigma_yaw_deg, no_yaw,
                                             trust_sigmas),
                         [&](double scale) { return estimators::ReadSensingLog(path, scale); });
      },
      py::arg("path"), py::arg("units"), py::arg("fix_center"), py::arg("sigma_pos"),
      py::arg("sigma_yaw_deg"), py::arg("no_yaw"), py::arg("trust_sigmas"));
  // Samples as a log's rows: t (N), names (N), positions (N x 3, the
  // units'), quaternions (N x 4, w x y z), with the log reader's checks.
  m.def(
      "calibrate_samples",
      [](const Eigen::VectorXd& t, const std::vector<std::string>& names, const Positions& p,
         const Quaternions& q, const std::string& units,
         const std::optional<Eigen::Vector2d>& fix_center, double sigma_pos_m, double sigma_yaw_deg,
         bool no_yaw, bool trust_sigmas) {
        const Eigen::Index n = t.size();
        if (Eigen::Index(names.size()) != n || p.rows() != n || q.rows() != n) {
          throw py::value_error("calibrate: t, names, positions and quaternions differ in length");
        }
        if (!t.allFinite() || !p.allFinite() || !q.allFinite()) {
          throw py::value_error("calibrate: the samples must be finite");
        }
        return Calibrate("samples",
                         CalibrateSettingsOf(units, fix_center, sigma_pos_m, sigma_yaw_deg, no_yaw,
                                             trust_sigmas),
                         [&](double scale) {
                           estimators::SensingLogRows rows("samples", scale);
                           for (Eigen::Index k = 0; k < n; ++k) {
                             rows.Add(int(k) + 1, t[k], names[std::size_t(k)], p.row(k).transpose(),
                                      q.row(k).transpose());
                           }
                           return rows.Take();
                         });
      },
      py::arg("t"), py::arg("names"), py::arg("positions"), py::arg("quaternions"),
      py::arg("units"), py::arg("fix_center"), py::arg("sigma_pos"), py::arg("sigma_yaw_deg"),
      py::arg("no_yaw"), py::arg("trust_sigmas"));
}

}  // namespace
}  // namespace lynxstack::python

PYBIND11_MODULE(_lynxstack, m) {
  using namespace lynxstack::python;
  m.doc() = "The compiled part of lynxstack (use the lynxstack package).";
  RegisterExceptions();
  m.def("fk", &Fk, py::arg("q"));
  m.def("ik", &Ik, py::arg("T"), py::arg("q_reference") = std::nullopt);
  m.def("score", &Score, py::arg("text"), py::arg("source"), py::arg("rule"));
  m.def("course", &Course);
  m.def("match", &Match, py::arg("red"), py::arg("blue"), py::arg("seed"), py::arg("duration"),
        py::arg("sensing"), py::arg("fault"), py::arg("replay"), py::arg("clock"),
        py::arg("python"), py::arg("compat"), py::arg("script_timeout"), py::arg("script_log_mb"),
        py::arg("script_memory_mb"));
  m.def("bench_match", &BenchMatch, py::arg("red"), py::arg("blue"), py::arg("first"),
        py::arg("last"), py::arg("duration"), py::arg("sensing"), py::arg("blocks"),
        py::arg("per_match"), py::arg("vs_idle"), py::arg("tracker_solve_every"), py::arg("clock"),
        py::arg("python"), py::arg("compat"), py::arg("script_timeout"), py::arg("script_log_mb"),
        py::arg("script_memory_mb"));
  m.def("trials", &Trials, py::arg("test"), py::arg("trials"), py::arg("seed"), py::arg("policy"),
        py::arg("opponent"), py::arg("sensing"), py::arg("fault"), py::arg("jobs"),
        py::arg("time_limit"), py::arg("out"), py::arg("shard"), py::arg("clock"),
        py::arg("python"), py::arg("compat"), py::arg("script_timeout"), py::arg("script_log_mb"),
        py::arg("script_memory_mb"));
  m.def("tournament", &Tournament, py::arg("entrants"), py::arg("first"), py::arg("last"),
        py::arg("out"), py::arg("sensing"), py::arg("duration"), py::arg("jobs"), py::arg("shard"),
        py::arg("replays"), py::arg("time_limit"), py::arg("python"), py::arg("compat"),
        py::arg("script_timeout"), py::arg("script_log_mb"), py::arg("script_memory_mb"));
  BindCalibrate(m);
  BindSimulator(m);
}
