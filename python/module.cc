// _lynxstack: the compiled part of the `lynxstack` Python module. Each
// function returns what the command-line tool computes for the same input,
// through the same library calls (and, where the tool prints JSON, the same
// JSON text, which lynxstack/__init__.py turns into a dict). Bad input
// raises ValueError with the tool's one-line message; nothing here aborts
// the interpreter.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <signal.h>

#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.h"
#include "json_output.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/core/state_file.h"
#include "lynxstack/core/stop_request.h"
#include "lynxstack/sim/sim_config.h"
#include "simulator.h"

namespace py = pybind11;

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
std::string ScoreJson(const std::string& text, const std::string& source, const std::string& rule) {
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
  return app::MatchScoreToJson(ScoreMatch(blocks, options)).dump(2);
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
  d["control_period_s"] = sim::SimConfig().control_period_s;
  return d;
}

// Redirects a standard stream into a string for its lifetime.
class Capture {
 public:
  explicit Capture(std::ostream& stream) : stream_(stream), old_(stream.rdbuf(text_.rdbuf())) {}
  ~Capture() { stream_.rdbuf(old_); }
  Capture(const Capture&) = delete;
  Capture& operator=(const Capture&) = delete;
  std::string text() const { return text_.str(); }

 private:
  std::ostream& stream_;
  std::ostringstream text_;
  std::streambuf* old_;
};

// While alive (on the interpreter's main thread, where Python handles
// signals, and while SIGINT is Python's KeyboardInterrupt): SIGINT requests a stop
// (core/stop_request.h) instead of waiting for the interpreter, which the command does not return
// to while it runs; Python's handler comes back after. stopped(): whether one came.
class StopOnSigint {
 public:
  StopOnSigint() {
    const py::module_ threading = py::module_::import("threading");
    const py::module_ signal = py::module_::import("signal");
    // Only in place of Python's own Ctrl-C (KeyboardInterrupt): a SIGINT
    // ignored, or handled by the program, stays as it is.
    active_ =
        threading.attr("current_thread")().is(threading.attr("main_thread")()) &&
        signal.attr("getsignal")(signal.attr("SIGINT")).is(signal.attr("default_int_handler"));
    if (!active_) return;
    ClearStopRequest();
    struct sigaction on_sigint {};
    on_sigint.sa_handler = [](int) { RequestStop(); };
    sigemptyset(&on_sigint.sa_mask);
    ::sigaction(SIGINT, &on_sigint, &previous_);
  }
  ~StopOnSigint() {
    if (!active_) return;
    ::sigaction(SIGINT, &previous_, nullptr);
    ClearStopRequest();
  }
  StopOnSigint(const StopOnSigint&) = delete;
  StopOnSigint& operator=(const StopOnSigint&) = delete;
  bool stopped() const { return active_ && StopRequested(); }

 private:
  bool active_ = false;
  struct sigaction previous_ {};
};

// `lynxstack ARGS...` in this process (app::RunCommandLine: the command's
// own parsing, checks and work), its standard output and error captured.
// Returns (exit code, stdout, stderr) as main() would have exited and
// printed, the exit code kExitStopped if Ctrl-C stopped it. The GIL is
// released while the command's action runs. (std::cout and std::cerr are
// the process's: other C++ output in those seconds is captured too.)
py::tuple RunCommand(const std::vector<std::string>& args) {
  std::vector<std::string> argv_text = {"lynxstack"};
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  StopOnSigint stop;
  int code = app::kExitOk;
  std::string out, err;
  {
    Capture capture_out(std::cout), capture_err(std::cerr);
    code = app::RunCommandLine(int(argv.size()), argv.data(), [](const app::Action& action) {
      py::gil_scoped_release release;
      return action();
    });
    out = capture_out.text();
    err = capture_err.text();
  }
  if (stop.stopped()) code = app::kExitStopped;  // also when it came as the command ended
  return py::make_tuple(code, out, err);
}

}  // namespace
}  // namespace lynxstack::python

PYBIND11_MODULE(_lynxstack, m) {
  using namespace lynxstack::python;
  m.doc() = "The compiled part of lynxstack (use the lynxstack package).";
  m.def("fk", &Fk, py::arg("q"));
  m.def("ik", &Ik, py::arg("T"), py::arg("q_reference") = std::nullopt);
  m.def("score_json", &ScoreJson, py::arg("text"), py::arg("source"), py::arg("rule"));
  m.def("run_command", &RunCommand, py::arg("args"));
  m.attr("EXIT_STOPPED") = lynxstack::app::kExitStopped;
  m.def("course", &Course);
  BindSimulator(m);
}
