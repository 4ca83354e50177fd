#include "lynxstack/match/match_session.h"

#include <chrono>
#include <stdexcept>

#include "lynxstack/team/script_policy.h"

namespace lynxstack::match {
namespace {

sim::ReplayBelief BeliefOf(const Policy& policy) {
  sim::ReplayBelief b;
  if (const std::optional<control::RateBelief> rate = policy.turntable_rate()) {
    b.omega_rad_per_s = rate->omega_rad_per_s;
    b.omega_std_rad_per_s = rate->omega_std_rad_per_s;
  }
  b.grasp_W = policy.planned_grasp_W();
  return b;
}

std::vector<sim::ReplaySkill> SkillsOf(const Policy& policy) {
  std::vector<sim::ReplaySkill> skills;
  for (const control::SkillRecord& r : policy.statistics().skills) {
    skills.push_back({r.t_start_s, r.t_end_s, r.skill, r.target, r.succeeded, r.failure});
  }
  return skills;
}

// A policy's name in the replay: a script by its file's name, so that the
// same script gives the same replay from any folder.
std::string ReplayName(PolicyKind kind, const PolicyOptions& options) {
  if (kind != PolicyKind::kScript) return ToString(kind);
  if (options.script.external) return "external";
  return "script:" + options.script.path.substr(options.script.path.rfind('/') + 1);
}

sim::SimConfig WorldConfig(const MatchOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw std::invalid_argument("invalid match options: " + why);
  sim::SimConfig config;
  config.seed = options.seed;
  config.sensing = options.sensing;
  config.turntable = options.turntable;
  config.knock = options.knock;
  config.match_duration_s = options.duration_s;
  config.initial_blocks = options.initial_blocks;
  return config;
}

}  // namespace

struct MatchSession::Impl {
  // A team whose commands come from outside the library: Step returns what
  // the session was handed for this tick.
  class CommandedPolicy final : public Policy {
   public:
    PolicyKind kind() const override { return PolicyKind::kCommanded; }
    JointCommand Step(const Observation&) override { return next_; }
    const control::PolicyStatistics& statistics() const override { return stats_; }
    void set_next(const JointCommand& c) { next_ = c; }

   private:
    JointCommand next_;
    control::PolicyStatistics stats_;
  };

  explicit Impl(const SessionOptions& o)
      : options(o.match),
        wall_start(std::chrono::steady_clock::now()),
        world(WorldConfig(o.match)),
        red_options(o.match.red_options),
        blue_options(o.match.blue_options) {
    if (o.replay_in_memory) {
      replay.emplace(world);
    } else if (!options.replay_path.empty()) {
      replay.emplace(options.replay_path, world);
      replay_to_file = true;
    }
    red_options.script.clock = blue_options.script.clock = options.clock;
    // Both scripts (if any) start here, before either is waited for.
    red = PolicyFor(options.red, Team::kRed, red_options);
    blue = PolicyFor(options.blue, Team::kBlue, blue_options);
    if (replay) WriteFrame();
  }

  // The policy for `kind`; the session keeps a commanded team's and a
  // script's by their own types too (it hands the one its commands, serves
  // the other's requests and reads its report).
  std::unique_ptr<Policy> PolicyFor(PolicyKind kind, Team team, const PolicyOptions& o) {
    const int k = team == Team::kRed ? 0 : 1;
    if (kind == PolicyKind::kCommanded) {
      auto p = std::make_unique<CommandedPolicy>();
      commanded[k] = p.get();
      return p;
    }
    if (kind == PolicyKind::kScript) {
      std::unique_ptr<team::ScriptPolicy> p = MakeScriptPolicy(team, o);
      script[k] = p.get();
      scripts.push_back(p.get());
      return p;
    }
    return MakePolicy(kind, team, o);
  }

  void WriteFrame() {
    const sim::ReplayBeliefs beliefs{BeliefOf(*red), BeliefOf(*blue)};
    replay->WriteFrame(world, &beliefs);
  }

  void ObserveOnce() {
    if (observed) return;
    observations[0] = world.Observe(Team::kRed);
    observations[1] = world.Observe(Team::kBlue);
    observed = true;
  }

  MatchOptions options;
  std::chrono::steady_clock::time_point wall_start;
  sim::CourseSim world;
  WorldTally tally;  // each team's statistics, as the world saw them
  PolicyOptions red_options, blue_options;
  std::optional<sim::ReplayWriter> replay;
  std::unique_ptr<Policy> red, blue;
  CommandedPolicy* commanded[2] = {nullptr, nullptr};
  team::ScriptPolicy* script[2] = {nullptr, nullptr};
  std::vector<team::ScriptPolicy*> scripts;  // those of script[] that are set
  control::CommandGuard red_guard{LynxModel::Al5d()}, blue_guard{LynxModel::Al5d()};
  Observation observations[2];
  std::vector<double> controller_ms[2];
  bool observed = false;
  bool replay_to_file = false;
  bool finished = false;
};

MatchSession::MatchSession(const SessionOptions& options)
    : impl_(std::make_unique<Impl>(options)) {}

MatchSession::~MatchSession() = default;

bool MatchSession::over() const { return impl_->world.match_over(); }
double MatchSession::time_s() const { return impl_->world.time_s(); }
bool MatchSession::commanded(Team team) const {
  return (team == Team::kRed ? impl_->options.red : impl_->options.blue) == PolicyKind::kCommanded;
}

const Observation& MatchSession::observation(Team team) {
  impl_->ObserveOnce();
  return impl_->observations[team == Team::kRed ? 0 : 1];
}

bool MatchSession::Step(const std::optional<JointCommand>& red,
                        const std::optional<JointCommand>& blue, std::string* why) {
  Impl& s = *impl_;
  if (s.finished) {
    *why = "the match was finished";
    return false;
  }
  if (s.world.match_over()) {
    *why = "the match is over (t = " + std::to_string(s.world.time_s()) + " s)";
    return false;
  }
  for (const auto& [team, command] : {std::pair{Team::kRed, &red}, {Team::kBlue, &blue}}) {
    if (commanded(team) != command->has_value()) {
      *why = std::string(ToString(team)) + (commanded(team)
                                                ? " is commanded: its command is missing"
                                                : " is driven by its policy: it takes no command");
      return false;
    }
    if (commanded(team)) s.commanded[team == Team::kRed ? 0 : 1]->set_next(**command);
  }
  // Both observe the same instant; both commands apply over the next period.
  s.ObserveOnce();
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const JointCommand c_red = s.red->Step(s.observations[0]);
  const auto t1 = Clock::now();
  const JointCommand c_blue = s.blue->Step(s.observations[1]);
  const auto t2 = Clock::now();
  s.controller_ms[0].push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  s.controller_ms[1].push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
  s.world.SetCommand(Team::kRed, s.red_guard.Apply(c_red));
  s.world.SetCommand(Team::kBlue, s.blue_guard.Apply(c_blue));
  s.observed = false;
  s.world.Step();
  s.tally.Update(s.world);
  if (s.replay) s.WriteFrame();
  return true;
}

MatchScore MatchSession::Score() const { return impl_->world.Score(); }
const sim::CourseSim& MatchSession::world() const { return impl_->world; }
const control::Policy& MatchSession::policy(Team team) const {
  return team == Team::kRed ? *impl_->red : *impl_->blue;
}
const std::vector<team::ScriptPolicy*>& MatchSession::scripts() const { return impl_->scripts; }

void MatchSession::SaveReplay(const std::string& path) const {
  const Impl& s = *impl_;
  if (!s.replay) throw std::logic_error("MatchSession::SaveReplay: no replay is kept");
  s.replay->SaveAs(path, s.world, {ReplayName(s.options.red, s.red_options), SkillsOf(*s.red)},
                   {ReplayName(s.options.blue, s.blue_options), SkillsOf(*s.blue)});
}

MatchResult MatchSession::Finish() {
  Impl& s = *impl_;
  if (!s.finished) {
    for (team::ScriptPolicy* p : s.scripts) p->EndMatch();
    if (s.replay_to_file) {
      s.replay->WriteSkills(Team::kRed, ReplayName(s.options.red, s.red_options), SkillsOf(*s.red));
      s.replay->WriteSkills(Team::kBlue, ReplayName(s.options.blue, s.blue_options),
                            SkillsOf(*s.blue));
      s.replay->Finish(s.world);
    }
    s.finished = true;
  }
  MatchResult result;
  result.score = s.world.Score();
  result.red = {s.options.red, s.red->statistics(), s.red_guard.statistics(),
                std::nullopt,  s.controller_ms[0],  {}};
  result.blue = {s.options.blue, s.blue->statistics(), s.blue_guard.statistics(),
                 std::nullopt,   s.controller_ms[1],   {}};
  result.red.world = s.tally.Result(Team::kRed, result.score);
  result.blue.world = s.tally.Result(Team::kBlue, result.score);
  if (s.script[0] != nullptr) result.red.script = s.script[0]->report();
  if (s.script[1] != nullptr) result.blue.script = s.script[1]->report();
  result.events = s.world.events();
  result.final_blocks = s.world.TrueBlockStates();
  result.sim_time_s = s.world.time_s();
  result.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - s.wall_start).count();
  return result;
}

}  // namespace lynxstack::match
