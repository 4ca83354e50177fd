#include "lynxstack/control/policies/policy.h"

namespace lynxstack::control {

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
    case PolicyKind::kParker:
      return "parker";
    case PolicyKind::kSwinger:
      return "swinger";
    case PolicyKind::kHoverer:
      return "hoverer";
    case PolicyKind::kScript:
      return "script";
    case PolicyKind::kCommanded:
      return "commanded";
  }
  return "unknown";
}

bool ParsePolicyKind(const std::string& text, PolicyKind* kind) {
  if (text == "optimal-forecast") {
    *kind = PolicyKind::kOptimal;
    return true;
  }
  for (PolicyKind k :
       {PolicyKind::kNone, PolicyKind::kSeed, PolicyKind::kOptimal, PolicyKind::kSweeper,
        PolicyKind::kRammer, PolicyKind::kParker, PolicyKind::kSwinger, PolicyKind::kHoverer}) {
    if (text == ToString(k)) {
      *kind = k;
      return true;
    }
  }
  return false;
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

}  // namespace lynxstack::control
