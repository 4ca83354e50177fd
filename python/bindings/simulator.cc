// _lynxstack.Simulator: a match one control tick at a time
// (match::MatchSession) for a controller written in Python. The session
// is PlayMatch's loop: a Simulator whose teams are both built-in policies,
// stepped to the end, is `lynxstack match` for the same settings.

#include "simulator.h"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "calls.h"
#include "lynxstack/api/json.h"
#include "lynxstack/api/match_json.h"
#include "lynxstack/api/team_policy.h"
#include "lynxstack/control/belief/arm_forecast.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/match/match_session.h"
#include "lynxstack/trials/trial_settings.h"

namespace lynxstack::python {
namespace {

using Matrix4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;

Team TeamNamed(const std::string& name) {
  if (name == "red") return Team::kRed;
  if (name == "blue") return Team::kBlue;
  throw py::value_error("Simulator: team must be 'red' or 'blue', not '" + name + "'");
}

py::dict ArmDict(const ArmState& a) {
  py::dict d;
  d["q"] = JointVector(a.q);
  d["qd"] = JointVector(a.qd);
  d["gripper_mm"] = a.gripper_mm;
  d["gripper_rate_mm_per_s"] = a.gripper_rate_mm_per_s;
  return d;
}

py::dict ObservationDict(const Observation& o) {
  py::dict d = ArmDict(o.own);
  d["t"] = o.t_s;
  d["team"] = ToString(o.team);
  d["opponent"] = ArmDict(o.opponent);
  py::list blocks;
  for (const BlockSample& b : o.blocks) {
    py::dict s;
    s["name"] = b.name;
    s["t"] = b.capture_time_s;
    s["pose"] = Matrix4(b.X_WB.matrix());
    blocks.append(s);
  }
  d["blocks"] = blocks;
  d["collided"] = o.collided;
  return d;
}

// A command as Python gives it: six numbers (q1..q5 in rad, the gripper in
// mm), or {"q": 5 values, "gripper_mm": g[, "qd": 5 values]}.
JointCommand CommandOf(const std::string& team, const py::handle& c) {
  const std::string what = "Simulator.step: " + team + "'s command";
  JointCommand out;
  try {
    if (py::isinstance<py::dict>(c)) {
      const py::dict d = py::reinterpret_borrow<py::dict>(c);
      for (const auto& [key, value] : d) {
        const std::string k = py::str(key);
        if (k != "q" && k != "qd" && k != "gripper_mm") {
          throw py::value_error(what + ": unknown key '" + k + "' (q, qd, gripper_mm)");
        }
      }
      if (!d.contains("q") || !d.contains("gripper_mm")) {
        throw py::value_error(what + ": needs 'q' (5 values) and 'gripper_mm'");
      }
      out.q_ref = d["q"].cast<JointVector>();
      out.gripper_mm = d["gripper_mm"].cast<double>();
      if (d.contains("qd")) out.qd_ref = d["qd"].cast<JointVector>();
    } else {
      const Eigen::VectorXd v = c.cast<Eigen::VectorXd>();
      if (v.size() != kNumArmJoints + 1) {
        throw py::value_error(what + ": needs 6 values (q1..q5 in rad, the gripper in mm), not " +
                              std::to_string(v.size()));
      }
      out.q_ref = v.head<kNumArmJoints>();
      out.gripper_mm = v[kNumArmJoints];
    }
  } catch (const py::cast_error&) {
    throw py::value_error(what + ": not 6 numbers, nor a dict of q, qd and gripper_mm");
  }
  if (!out.q_ref.allFinite() || !out.qd_ref.allFinite() || !std::isfinite(out.gripper_mm)) {
    throw py::value_error(what + " is not finite");
  }
  return out;
}

// A team's forecast of the other arm (control::ArmForecast), fed each tick
// what that team observes: the other arm's joints, and as the goals it may
// head for the latest sensed position of every block seen (never dropped)
// and the team's own gripper: as the optimal policy feeds its own
// (OpponentView), but from the raw samples, not BlockMemory's.
class ObservedForecast {
 public:
  explicit ObservedForecast(Team own)
      : own_(own), model_(LynxModel::Al5d()), forecast_(model_, own) {}

  void Update(const lynxstack::Observation& o) {
    const Eigen::Isometry3d X_BW = X_WBase(own_).inverse();
    for (const BlockSample& b : o.blocks) latest_B_[b.name] = X_BW * b.X_WB.translation();
    std::vector<Eigen::Vector3d> goals_B;
    for (const auto& [name, p_B] : latest_B_) goals_B.push_back(p_B);
    const Eigen::Vector3d own_gripper_B = EndEffectorPose(model_, o.own.q).translation();
    goals_B.push_back(own_gripper_B);
    forecast_.Update(o.t_s, o.opponent, goals_B, own_gripper_B);
  }

  // The forecast as Python sees it: world frame, SI units.
  py::dict ToDict() const {
    const control::ArmForecast& f = forecast_;
    py::dict d;
    d["t"] = f.t_s();
    d["most_likely"] = control::ToString(f.most_likely());
    d["chased"] = f.pursuit_usable();
    d["period_s"] = f.period_s() > 0.0 ? py::object(py::float_(f.period_s())) : py::none();
    d["rest_remaining_s"] = f.rest_remaining_s();
    const ocp::ArmOccupancy occupancy = f.Occupancy();
    const int steps = occupancy.step_count();
    py::dict weights, errors, joints;
    for (int h = 0; h < control::kNumArmHypotheses; ++h) {
      const auto hypothesis = control::ArmHypothesis(h);
      const char* name = control::ToString(hypothesis);
      weights[name] = f.weights()[std::size_t(h)];
      Eigen::Vector3d e;
      for (int k = 0; k < 3; ++k)
        e[k] = f.Error(hypothesis, control::ArmForecast::kScoredHorizonsS[std::size_t(k)]);
      errors[name] = e;
      Eigen::MatrixXd q(steps, kNumArmJoints);
      for (int k = 0; k < steps; ++k)
        q.row(k) = f.Predict(hypothesis, k * occupancy.dt_s()).transpose();
      joints[name] = q;
    }
    d["weights"] = weights;
    d["error_m"] = errors;
    d["error_horizons_s"] = std::vector<double>(control::ArmForecast::kScoredHorizonsS.begin(),
                                                control::ArmForecast::kScoredHorizonsS.end());
    Eigen::VectorXd times(steps);
    py::list capsules;
    const Eigen::Isometry3d& X_WB = X_WBase(own_);
    for (int k = 0; k < steps; ++k) {
      times[k] = occupancy.t0_s() + k * occupancy.dt_s();
      const std::vector<ocp::Capsule>& step = occupancy.step(k);
      Eigen::MatrixXd c(Eigen::Index(step.size()), 7);
      for (std::size_t i = 0; i < step.size(); ++i) {
        c.row(Eigen::Index(i)) << (X_WB * step[i].a).transpose(), (X_WB * step[i].b).transpose(),
            step[i].radius_m;
      }
      capsules.append(c);
    }
    d["times"] = times;
    d["q"] = joints;
    d["capsules"] = capsules;
    return d;
  }

 private:
  Team own_;
  LynxModel model_;
  control::ArmForecast forecast_;
  std::map<std::string, Eigen::Vector3d> latest_B_;
};

class Simulator {
 public:
  Simulator(std::uint64_t seed, double duration_s, const std::string& sensing,
            const std::string& red, const std::string& blue, const std::string& fault,
            bool record_replay, const std::string& python, const std::string& compat, bool forecast)
      : seed_(seed), fault_(fault) {
    match::SessionOptions o;
    match::MatchOptions& m = o.match;
    m.seed = seed;
    if (!(duration_s >= 0.02 && duration_s <= 3600.0)) {
      throw py::value_error("Simulator: duration must be in [0.02, 3600] s, not " +
                            std::to_string(duration_s));
    }
    m.duration_s = duration_s;
    if (sensing != "camera" && sensing != "exact") {
      throw py::value_error("Simulator: sensing must be 'camera' or 'exact', not '" + sensing +
                            "'");
    }
    m.sensing = sensing == "exact" ? sim::SensingConfig::Exact() : sim::SensingConfig::Camera();
    api::ScriptSettings script;
    script.clock = "lockstep";  // the Simulator steps when its caller does
    script.python = python;
    script.compat = compat;
    if (!compat.empty() && compat != "2020") {
      throw py::value_error("Simulator: compat must be None or '2020', not '" + compat + "'");
    }
    const auto team_policy = [&](const std::string& name, Team team, control::PolicyKind* kind,
                                 match::PolicyOptions* options) {
      if (name == "commanded") {
        *kind = control::PolicyKind::kCommanded;
        return;
      }
      try {
        api::ParseTeamPolicy(std::string("Simulator: ") + ToString(team), name, team,
                             api::ScriptLogBase("", name), script, kind, options);
      } catch (const api::BadRequest& e) {
        throw py::value_error(std::string(e.what()) + " (or 'commanded': your commands)");
      }
    };
    team_policy(red, Team::kRed, &m.red, &m.red_options);
    team_policy(blue, Team::kBlue, &m.blue, &m.blue_options);
    trials::Fault f;
    if (!trials::ParseFault(fault, &f) || f == trials::Fault::kSweeper ||
        f == trials::Fault::kRammer) {
      throw py::value_error(
          "Simulator: fault must be none, dropouts, latency, noise, rate-step or knock, not '" +
          fault + "' (the sweeper and the rammer are policies: blue='sweeper')");
    }
    trials::ApplyFault(f, trials::kRateStepInMatchS, &m.sensing, &m.turntable, &m.knock);
    std::string why;
    if (!m.IsValid(&why)) throw py::value_error("Simulator: " + why);
    o.replay_in_memory = record_replay;
    session_ = WithSolvers([&] { return std::make_unique<match::MatchSession>(o); });
    sensing_name_ = m.sensing.name;
    duration_s_ = duration_s;
    if (forecast) {
      forecasts_[0].emplace(Team::kRed);
      forecasts_[1].emplace(Team::kBlue);
      WithSolvers([&] { UpdateForecasts(); });
    }
  }

  double t() const {
    return WithSolvers([&] { return session_->time_s(); });
  }
  bool over() const {
    return WithSolvers([&] { return session_->over(); });
  }

  py::dict Observation(const std::string& team) {
    const Team t = TeamNamed(team);
    const lynxstack::Observation o =
        WithSolvers([&] { return lynxstack::Observation(session_->observation(t)); });
    return ObservationDict(o);
  }

  void Step(const py::object& red, const py::object& blue) {
    if (finished_) throw py::value_error("Simulator.step: the match was finished by result()");
    std::optional<JointCommand> r, b;
    if (!red.is_none()) r = CommandOf("red", red);
    if (!blue.is_none()) b = CommandOf("blue", blue);
    // The tick runs under the solvers' lock, the GIL released: another
    // thread's match or Simulator waits for it, not for the interpreter.
    // (Python's own objects are not touched meanwhile; a second thread
    // stepping this same Simulator waits for the lock too.)
    std::string why;
    // (The forecasts are fed the new tick's observations under the same
    // lock: a forecast read from another thread is never a tick behind.)
    const bool stepped = WithSolvers([&] {
      if (!session_->Step(r, b, &why)) return false;
      UpdateForecasts();
      return true;
    });
    if (!stepped) throw py::value_error("Simulator.step: " + why);
  }

  py::dict Forecast(const std::string& team) const {
    const Team t = TeamNamed(team);
    const std::optional<ObservedForecast>& f = forecasts_[t == Team::kRed ? 0 : 1];
    if (!f) {
      throw py::value_error(
          "Simulator.forecast: this simulator keeps no forecast (Simulator(..., forecast=True))");
    }
    // A copy taken under the lock (a tick of another thread may be updating
    // it), turned into Python objects with the GIL held.
    const ObservedForecast copy = WithSolvers([&] { return *f; });
    return copy.ToDict();
  }

  py::object Score() const {
    return ToPython(api::MatchScoreToJson(WithSolvers([&] { return session_->Score(); })));
  }

  void Replay(const std::string& path) const {
    try {
      WithSolvers([&] { session_->SaveReplay(path); });
    } catch (const std::logic_error&) {
      throw py::value_error(
          "Simulator.replay: this simulator keeps no replay (record_replay=False)");
    } catch (const std::runtime_error& e) {
      throw py::value_error(std::string("Simulator.replay: ") + e.what());
    }
  }

  py::object Result() {
    finished_ = true;
    const match::MatchResult result = WithSolvers([&] { return session_->Finish(); });
    return ToPython(api::MatchResultToJson(
        result, {seed_, duration_s_, sensing_name_, fault_, team::Clock::kLockstep}));
  }

  // (Under the solvers' lock.)
  void UpdateForecasts() {
    for (const Team t : {Team::kRed, Team::kBlue}) {
      std::optional<ObservedForecast>& f = forecasts_[t == Team::kRed ? 0 : 1];
      if (f) f->Update(lynxstack::Observation(session_->observation(t)));
    }
  }

  // Its policies' planners and a script's process go with it, under the
  // solvers' lock (an Ipopt application is freed).
  ~Simulator() {
#if PY_VERSION_HEX >= 0x030D0000
    const bool finalizing = Py_IsFinalizing();
#else
    const bool finalizing = _Py_IsFinalizing();
#endif
    if (finalizing) return;  // the interpreter's exit: no thread is left to wait for
    SolverLock lock(/*interruptible=*/false);
    py::gil_scoped_release release;
    session_.reset();
  }

 private:
  std::uint64_t seed_;
  double duration_s_ = 60.0;
  std::string fault_, sensing_name_;
  bool finished_ = false;
  std::unique_ptr<match::MatchSession> session_;
  std::array<std::optional<ObservedForecast>, 2> forecasts_;  // red's, blue's
};

}  // namespace

void BindSimulator(py::module_& m) {
  py::class_<Simulator>(m, "Simulator")
      .def(py::init<std::uint64_t, double, const std::string&, const std::string&,
                    const std::string&, const std::string&, bool, const std::string&,
                    const std::string&, bool>(),
           py::arg("seed"), py::arg("duration"), py::arg("sensing"), py::arg("red"),
           py::arg("blue"), py::arg("fault"), py::arg("record_replay"), py::arg("python"),
           py::arg("compat"), py::arg("forecast"))
      .def_property_readonly("t", &Simulator::t)
      .def_property_readonly("over", &Simulator::over)
      .def("observation", &Simulator::Observation, py::arg("team"))
      .def("step", &Simulator::Step, py::arg("red"), py::arg("blue"))
      .def("score", &Simulator::Score)
      .def("replay", &Simulator::Replay, py::arg("path"))
      .def("forecast", &Simulator::Forecast, py::arg("team"))
      .def("result", &Simulator::Result);
}

}  // namespace lynxstack::python
