#include "lynxstack/match/policy_factory.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "lynxstack/control/policies/hostile_policies.h"
#include "lynxstack/control/policies/none_policy.h"
#include "lynxstack/control/policies/optimal_policy.h"
#include "lynxstack/control/policies/seed_policy.h"
#include "lynxstack/team/script_policy.h"

namespace lynxstack::match {

bool ParsePolicyName(const std::string& text, PolicyKind* kind, std::string* script_path,
                     std::string* why) {
  const std::string prefix = "script:";
  if (text.rfind(prefix, 0) != 0) {
    if (ParsePolicyKind(text, kind)) return true;
    *why = "'" + text +
           "' is not optimal, seed, none, sweeper, rammer, parker, swinger, hoverer or "
           "script:PATH";
    return false;
  }
  const std::string path = text.substr(prefix.size());
  if (path.empty()) {
    *why = "script: names no file";
    return false;
  }
  std::unique_ptr<char, decltype(&std::free)> absolute(::realpath(path.c_str(), nullptr),
                                                       &std::free);
  struct stat st;
  if (!absolute || ::stat(absolute.get(), &st) != 0 || !S_ISREG(st.st_mode) ||
      ::access(absolute.get(), R_OK) != 0) {
    *why = "script: cannot read '" + path + "'";
    return false;
  }
  *kind = PolicyKind::kScript;
  *script_path = absolute.get();
  return true;
}

std::unique_ptr<Policy> MakePolicy(PolicyKind kind, Team team, const PolicyOptions& options) {
  switch (kind) {
    case PolicyKind::kNone:
      return std::make_unique<control::NonePolicy>();
    case PolicyKind::kSeed: {
      control::SeedPolicyOptions o;
      o.blocks = options.blocks;
      return std::make_unique<control::SeedPolicy>(team, o);
    }
    case PolicyKind::kOptimal: {
      control::OptimalPolicyOptions o;
      o.blocks = options.blocks;
      o.tracker.solve_every = options.tracker_solve_every;
      return std::make_unique<control::OptimalPolicy>(team, o);
    }
    case PolicyKind::kSweeper:
      return std::make_unique<control::SweeperPolicy>(team);
    case PolicyKind::kRammer:
      return std::make_unique<control::RammerPolicy>(team);
    case PolicyKind::kParker:
      return std::make_unique<control::ParkerPolicy>(team);
    case PolicyKind::kSwinger:
      return std::make_unique<control::SwingerPolicy>(team);
    case PolicyKind::kHoverer:
      return std::make_unique<control::HovererPolicy>(team);
    case PolicyKind::kScript:
      return MakeScriptPolicy(team, options);
    case PolicyKind::kCommanded:
      throw std::invalid_argument("MakePolicy: a commanded team's commands come from its session");
  }
  return std::make_unique<control::NonePolicy>();
}

std::unique_ptr<team::ScriptPolicy> MakeScriptPolicy(Team team, const PolicyOptions& options) {
  return std::make_unique<team::ScriptPolicy>(team, options.script);
}

}  // namespace lynxstack::match
