#include "lynxstack/control/policy.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "lynxstack/control/fault_opponents.h"
#include "lynxstack/control/optimal_policy.h"
#include "lynxstack/control/script_policy.h"
#include "lynxstack/control/seed_policy.h"

namespace lynxstack::control {
namespace {

// The arm holds its start configuration, gripper open: it is still there as
// an obstacle.
class NonePolicy final : public Policy {
 public:
  PolicyKind kind() const override { return PolicyKind::kNone; }
  sim::JointCommand Step(const sim::Observation&) override { return {}; }
  const PolicyStatistics& statistics() const override { return stats_; }

 private:
  PolicyStatistics stats_;
};

}  // namespace

const char* ToString(PolicyKind kind) {
  switch (kind) {
    case PolicyKind::kNone:
      return "none";
    case PolicyKind::kSeed:
      return "seed";
    case PolicyKind::kOptimal:
      return "optimal";
    case PolicyKind::kSweeper:
      return "sweeper";
    case PolicyKind::kRammer:
      return "rammer";
    case PolicyKind::kScript:
      return "script";
    case PolicyKind::kCommanded:
      return "commanded";
  }
  return "unknown";
}

bool ParsePolicyKind(const std::string& text, PolicyKind* kind) {
  for (PolicyKind k : {PolicyKind::kNone, PolicyKind::kSeed, PolicyKind::kOptimal,
                       PolicyKind::kSweeper, PolicyKind::kRammer}) {
    if (text == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
}

bool ParsePolicyName(const std::string& text, PolicyKind* kind, std::string* script_path,
                     std::string* why) {
  const std::string prefix = "script:";
  if (text.rfind(prefix, 0) != 0) {
    if (ParsePolicyKind(text, kind)) return true;
    *why = "'" + text + "' is not optimal, seed, none, sweeper, rammer or script:PATH";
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

const char* ToString(BlockSet set) {
  switch (set) {
    case BlockSet::kAll:
      return "all";
    case BlockSet::kStaticOnly:
      return "static";
    case BlockSet::kDynamicOnly:
      return "dynamic";
  }
  return "unknown";
}

bool ParseBlockSet(const std::string& text, BlockSet* set) {
  for (BlockSet s : {BlockSet::kAll, BlockSet::kStaticOnly, BlockSet::kDynamicOnly}) {
    if (text == ToString(s)) {
      *set = s;
      return true;
    }
  }
  return false;
}

std::unique_ptr<Policy> MakePolicy(PolicyKind kind, Team team, const PolicyOptions& options) {
  switch (kind) {
    case PolicyKind::kNone:
      return std::make_unique<NonePolicy>();
    case PolicyKind::kSeed: {
      SeedPolicyOptions o;
      o.blocks = options.blocks;
      return std::make_unique<SeedPolicy>(team, o);
    }
    case PolicyKind::kOptimal: {
      OptimalPolicyOptions o;
      o.blocks = options.blocks;
      o.tracker.solve_every = options.tracker_solve_every;
      return std::make_unique<OptimalPolicy>(team, o);
    }
    case PolicyKind::kSweeper:
      return std::make_unique<SweeperPolicy>(team);
    case PolicyKind::kRammer:
      return std::make_unique<RammerPolicy>(team);
    case PolicyKind::kScript:
      return std::make_unique<ScriptPolicy>(team, options.script);
    case PolicyKind::kCommanded:
      throw std::invalid_argument("MakePolicy: a commanded team's commands come from its session");
  }
  return std::make_unique<NonePolicy>();
}

}  // namespace lynxstack::control
