#pragma once

// The policies a match can field, by name: the controller's built-in ones
// and a team's script (team/script_policy.h). The one place that knows
// every concrete policy.

#include <memory>
#include <string>

#include "lynxstack/control/policies/policy.h"
#include "lynxstack/team/script_config.h"

namespace lynxstack::team {
class ScriptPolicy;
}

namespace lynxstack::match {

using control::BlockSet;
using control::Policy;
using control::PolicyKind;

struct PolicyOptions {
  BlockSet blocks = BlockSet::kAll;
  // The optimal policy's tracker re-solves on every N-th update
  // (TrackerOptions::solve_every; bench match --tracker-solve-every).
  int tracker_solve_every = 3;  // TrackerOptions' default
  team::ScriptConfig script;    // kScript's
};

// A policy as the command line and the trials' rows name it: a built-in's
// name, or "script:PATH" (PATH made absolute, and checked to be a readable
// file). False with a one-line reason otherwise.
bool ParsePolicyName(const std::string& text, PolicyKind* kind, std::string* script_path,
                     std::string* why);

// A built-in policy, or a script's (MakeScriptPolicy). Throws
// std::invalid_argument for kCommanded (a MatchSession's own).
std::unique_ptr<Policy> MakePolicy(PolicyKind kind, Team team, const PolicyOptions& options = {});

// A script team's policy, by its own type (a match serves its requests and
// reads its report); its process starts here.
std::unique_ptr<team::ScriptPolicy> MakeScriptPolicy(Team team, const PolicyOptions& options);

}  // namespace lynxstack::match
