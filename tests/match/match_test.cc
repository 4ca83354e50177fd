// Full seeded matches in closed loop: what a working controller must
// achieve, not exact scores (those are in docs/RESULTS.md, over many seeds).

#include "lynxstack/match/match.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lynxstack/match/match_series.h"

namespace lynxstack::match {
namespace {

using namespace ::lynxstack::control;

// The longest time the policy spent between skills (deciding, waiting).
double LongestIdle(const PolicyStatistics& s) {
  double idle = 0.0;
  for (std::size_t k = 1; k < s.skills.size(); ++k) {
    idle = std::max(idle, s.skills[k].t_start_s - s.skills[k - 1].t_end_s);
  }
  return idle;
}

MatchResult Play(std::uint64_t seed, PolicyKind red, PolicyKind blue, sim::SensingConfig sensing) {
  MatchOptions o;
  o.seed = seed;
  o.red = red;
  o.blue = blue;
  o.sensing = sensing;
  return PlayMatch(o);
}

// The simulator's arm-to-arm contacts in the match (each start of one).
int ArmContacts(const MatchResult& r) {
  int contacts = 0;
  for (const sim::SimEvent& e : r.events) contacts += e.kind == sim::SimEventKind::kArmContact;
  return contacts;
}

TEST(Match, OptimalAloneStacksMostBlocksWhiteFacesUpUnderCameraSensing) {
  const MatchResult r =
      Play(101, PolicyKind::kOptimal, PolicyKind::kNone, sim::SensingConfig::Camera());
  const PolicyStatistics& s = r.red.stats;
  // All reachable statics and the five turntable blocks: 8 or 9 blocks.
  EXPECT_GE(r.score.red.num_blocks, 8);
  EXPECT_EQ(r.score.red.num_dynamic, 5);
  EXPECT_GE(r.score.red.side_bonus_sum, 2);
  EXPECT_GE(r.score.red.score, 180);
  EXPECT_EQ(s.interceptions_succeeded, s.interceptions_attempted);
  EXPECT_EQ(s.interceptions_closed, s.interceptions_attempted);
  EXPECT_EQ(s.drops, 0);
  EXPECT_EQ(s.safe_holds, 0);
  // No stall: between its skills it never waited a second.
  EXPECT_LT(LongestIdle(s), 1.0);
  EXPECT_EQ(r.score.blue.score, 0);
  // Every own block stacked or still on an own platform; the idle arm's
  // four statics where they began.
  const MatchSummary m = Summarise(101, r);
  EXPECT_EQ(m.red.blocks + m.red.blocks_left_on_platforms, 9);
  EXPECT_EQ(m.blue.blocks_left_on_platforms, 4);
}

// Seed 3, camera sensing: an interception at the table's far side used to
// end co-moving with the wrist where no lift reached (the block was let go
// on the table and knocked off it: 187 points). Plans are now taken only
// where the lift reaches: every block the fingers close on is lifted.
TEST(Match, OptimalAloneLiftsEveryTurntableBlockItGrasps) {
  const MatchResult r =
      Play(3, PolicyKind::kOptimal, PolicyKind::kNone, sim::SensingConfig::Camera());
  const PolicyStatistics& s = r.red.stats;
  EXPECT_EQ(r.score.red.num_dynamic, 5);
  EXPECT_EQ(s.interceptions_succeeded, s.interceptions_closed);
  EXPECT_GE(r.score.red.score, 200);
}

TEST(Match, SeedAloneStacksBlocksOfBothKinds) {
  const MatchResult r =
      Play(102, PolicyKind::kSeed, PolicyKind::kNone, sim::SensingConfig::Exact());
  const PolicyStatistics& s = r.red.stats;
  EXPECT_GE(s.picks_succeeded, 3);
  EXPECT_GE(s.interceptions_succeeded, 3);
  EXPECT_GE(r.score.red.num_blocks, 3);
  EXPECT_EQ(s.safe_holds, 0);
  // Alone, what the world saw is what the policy counted: every pick and
  // interception lifted its block, and it places only on its goal.
  const WorldStatistics& w = r.red.world;
  EXPECT_EQ(w.grasps, s.picks_succeeded + s.interceptions_succeeded);
  EXPECT_EQ(w.turntable_grasps, s.interceptions_succeeded);
  EXPECT_EQ(w.goal_places, s.places_succeeded);
  EXPECT_EQ(w.drops, 0);
  ASSERT_EQ(int(w.scoring.size()), r.score.red.num_blocks);
  for (const ScoringBlockTime& b : w.scoring) EXPECT_TRUE(b.t_s.has_value()) << b.block;
  EXPECT_EQ(r.blue.world.grasps + r.blue.world.knocked_out, 0);
}

// A turntable block red parked, took up again while the seed policy was
// still taking turntable blocks, and stacked.
bool StacksAParkedBlockInTheRace(const MatchResult& r) {
  // The seed's fingers closing on a turntable block, for the last time:
  // that block was on the table until then, so the race was on.
  double race_on_until_s = 0.0;
  for (const sim::SimEvent& e : r.events) {
    if (e.kind == sim::SimEventKind::kGrasp && e.arm == "blue" &&
        e.block.rfind("cube_dynamic", 0) == 0) {
      race_on_until_s = e.t_s;
    }
  }
  if (race_on_until_s <= 0.0) return false;
  // A turntable block red placed (parked), took up again before the race
  // was over, and placed on the tower.
  const std::vector<SkillRecord>& skills = r.red.stats.skills;
  bool stacked_in_race = false;
  for (std::size_t i = 0; i < skills.size(); ++i) {
    const SkillRecord& pick = skills[i];
    if (pick.skill != "top_pick" || !pick.succeeded || pick.t_start_s >= race_on_until_s ||
        pick.target.rfind("cube_dynamic", 0) != 0) {
      continue;
    }
    const bool parked_before =
        std::any_of(skills.begin(), skills.begin() + long(i), [&](const SkillRecord& k) {
          return k.skill == "place" && k.succeeded && k.target == pick.target;
        });
    const bool stacked_after = i + 1 < skills.size() && skills[i + 1].skill == "place" &&
                               skills[i + 1].succeeded && skills[i + 1].target == pick.target;
    stacked_in_race = stacked_in_race || (parked_before && stacked_after);
  }
  return stacked_in_race;
}

// Seed 213, exact sensing: red parks the turntable block it took (at
// 5.3 s) while the seed's arm works the table, stacks its statics, and is
// left with no block on the table it can take (the last one, which the
// seed tries for until it takes it at 45 s). It must not wait for the race
// to end with its parked block off the tower: after race_wait_s it stacks
// it (from 18.8 s). (Until commit 18db10f it waited. The case was seed 19
// as blue, then seeds 5, 20, 84, 101, 114 and 20 again as the policy
// changed; since c8fbfba's raise, of seeds 1 to 100 on camera and 101 to
// 260 on both presets, red, only 213 on exact plays it out.)
TEST(Match, OptimalStacksWhatItParkedWhenTheRaceStalls) {
  const MatchResult r =
      Play(213, PolicyKind::kOptimal, PolicyKind::kSeed, sim::SensingConfig::Exact());
  EXPECT_TRUE(StacksAParkedBlockInTheRace(r));
  EXPECT_GE(r.score.red.num_dynamic, 1);
  EXPECT_EQ(r.red.stats.safe_holds, 0);
}

// Races decided before they are run: no approach starts while the seed's
// gripper is within 8 cm of the grasp (RaceOptions::opponent_race_m, set
// as InterceptOptions::race_refused_within_m while the race is on).
// Tuning seeds 4, 5, 7, 8 and 9, exact sensing (where the seed's rate is
// exact and it races for every block): before the rule (and the forecast)
// 23 approaches started and 12 were lifted (52 %: the rest given up as the
// seed's arm came close); with the rule and the proximity veto 15 started
// and 14 were lifted; with the rule and the forecast (the veto gone) 15
// started and 15 were lifted, three a match. A working rule lifts nearly
// every approach it starts and takes no fewer blocks than the old one
// lifted.
TEST(Match, OptimalRunsOnlyTheRacesItWinsAgainstSeed) {
  int started = 0, lifted = 0, dynamic = 0;
  for (const std::uint64_t seed : {4, 5, 7, 8, 9}) {
    const MatchResult r =
        Play(seed, PolicyKind::kOptimal, PolicyKind::kSeed, sim::SensingConfig::Exact());
    started += r.red.stats.interceptions_attempted;
    lifted += r.red.stats.interceptions_succeeded;
    dynamic += r.score.red.num_dynamic;
    EXPECT_GT(r.score.red.score, r.score.blue.score) << "seed " << seed;
  }
  EXPECT_GE(lifted, 0.9 * started) << lifted << " of " << started;
  EXPECT_GE(dynamic, 12);
}

// Against itself: the arms keep out of each other's way (the race rule
// holds each back from a block the other's gripper is at) and neither
// waits on the other for good: every turntable block ends in a goal, no
// arm contact, no stall. (Before the rule, tuning seeds 1-30 on exact
// sensing had 17 arm contacts; with it none.)
TEST(Match, OptimalAgainstItselfNeitherCollidesNorDeadlocks) {
  for (const std::uint64_t seed : {2, 3}) {
    const MatchResult r =
        Play(seed, PolicyKind::kOptimal, PolicyKind::kOptimal, sim::SensingConfig::Exact());
    EXPECT_LE(ArmContacts(r), 1) << "seed " << seed;
    EXPECT_EQ(r.score.red.num_dynamic + r.score.blue.num_dynamic, 5) << "seed " << seed;
    EXPECT_LT(r.red.stats.longest_stall_s, 5.0) << "seed " << seed;
    EXPECT_LT(r.blue.stats.longest_stall_s, 5.0) << "seed " << seed;
  }
}

// Report seed 2021, exact sensing, alone: three turntable blocks 28 to 37
// mm apart. Judged against each neighbour's circumscribed disc no face of
// any could be taken (16 of 18 plans failed, 94 points); against their
// squares (ocp/finger_clearance.h) every turntable block is taken.
TEST(Match, OptimalTakesTurntableBlocksThatSitCloseTogether) {
  const MatchResult r =
      Play(2021, PolicyKind::kOptimal, PolicyKind::kNone, sim::SensingConfig::Exact());
  EXPECT_EQ(r.score.red.num_dynamic, 5);
  EXPECT_GE(r.score.red.score, 230);
  EXPECT_LE(r.red.stats.planner_failures, 2);
}

// Tuning seed 1016, camera, alone: the first block went down at a yaw 26
// degrees from the stacking grip's, which holds every block above the
// second; the tower of eight rocked by itself (Bullet's box contacts on
// squares turned from each other: placement.h, kAlignedSquareYawRad) and
// the ninth block brought it down, 16 points. The first block square to
// the stacking grip's yaw: 249.
TEST(Match, OptimalStacksNineBlocksSquareOnEachOtherWithoutToppling) {
  const MatchResult r =
      Play(1016, PolicyKind::kOptimal, PolicyKind::kNone, sim::SensingConfig::Camera());
  EXPECT_EQ(r.red.stats.towers_toppled, 0);
  EXPECT_GE(r.score.red.score, 230);
}

// Tuning seed 1, camera, red against seed: the seed policy goes for the
// table's blocks from the first tick. Its first one, just lifted, still
// counted as on the table (6 mm up, seen at the seed's gripper), and the
// match plan, reckoning five blocks left instead of four, took a static
// first: red 85 to blue's 83. Not counted (OpponentView::Holds), red races
// for the table's blocks at once and takes three of them.
TEST(Match, OptimalRacesTheSeedPolicyForTheTableFromTheStart) {
  const MatchResult r =
      Play(1, PolicyKind::kOptimal, PolicyKind::kSeed, sim::SensingConfig::Camera());
  EXPECT_GE(r.score.red.num_dynamic, 3);
  EXPECT_GE(r.score.red.score - r.score.blue.score, 40);
}

// An arm parked over the table's centre, its open finger tips 20 mm over
// the blocks, touching none (the parker): red forecasts it still, plans
// every grasp into a window its occupancy leaves clear, and lifts at least
// three turntable blocks in 60 s without touching it (seed 1, camera).
// The proximity veto the optimal policy had until 2026-12 started no
// approach at all against such an arm: 22 points, the four statics.
TEST(Match, OptimalTakesTurntableBlocksPastAParkedArmWithoutTouchingIt) {
  const MatchResult r =
      Play(1, PolicyKind::kOptimal, PolicyKind::kParker, sim::SensingConfig::Camera());
  EXPECT_EQ(ArmContacts(r), 0);
  EXPECT_GE(r.red.stats.interceptions_succeeded, 3);
  EXPECT_GE(r.score.red.num_dynamic, 3);
}

// Against the sweeper (its open fingers cross the table at the blocks'
// height every 2 s): an interception that fails with the hand down at the
// table leaves the arm there, idle once the sweeper has cleared the
// table's blocks, and the sweeper strikes it on every pass: 36 contacts in
// seed 103 before an idle arm the forecast comes near was backed off, up
// and away (optimal-forecast; 0 since, 5 in seeds 101-110 against 100).
TEST(Match, OptimalForecastKeepsAnIdleArmOutOfTheSweepersPath) {
  const MatchResult r =
      Play(103, PolicyKind::kOptimal, PolicyKind::kSweeper, sim::SensingConfig::Camera());
  EXPECT_LE(ArmContacts(r), 2);
  EXPECT_GE(r.score.red.num_blocks - r.score.red.num_dynamic, 4);
}

// Against the rammer (it drives its gripper at the other's): the rammer is
// seen to chase red's gripper within the match's first seconds, and from
// then its whole reach (all the table but a cap its blocks seldom pass) is
// in the occupancy, so no approach starts and it is never run into: no
// contact (before the chaser hypothesis, 10.75 a match on seeds
// 20001-20020; in this seed 3, and 17 approaches started); the statics,
// beyond its reach, are stacked (20 points at least), and the policy never
// stalls. Its interceptions are tried again and again (every block every
// 0.5 s: 418 planner calls in this match), but those the forecast blocks
// are screened out in the cold start's search for a clear window, before
// any solve: the rest, which reach Ipopt, are not repeated without end
// (the proximity veto's policy made 430 solves in 10 matches before plans
// that keep failing were spaced out, 33 in this one).
TEST(Match, OptimalNeverRunsIntoTheRammerAndStacksItsStatics) {
  const MatchResult r =
      Play(1, PolicyKind::kOptimal, PolicyKind::kRammer, sim::SensingConfig::Camera());
  EXPECT_EQ(ArmContacts(r), 0);
  EXPECT_EQ(r.red.stats.interceptions_attempted, 0);
  EXPECT_GE(r.score.red.num_blocks - r.score.red.num_dynamic, 4);
  EXPECT_GE(r.score.red.score, 20);
  EXPECT_LT(r.red.stats.longest_stall_s, 5.0);
  std::size_t screened = 0;
  for (const SkillRecord& k : r.red.stats.skills) {
    screened += k.failure.find("no top grasp of the block is reachable") != std::string::npos &&
                k.failure.find("clear of the other arm's forecast") != std::string::npos;
  }
  EXPECT_GT(screened, 100u);
  EXPECT_LE(r.red.stats.planner_solve_ms.size() - screened, 60u);
}

// The optimal policy's first choice waits to see whether the other arm
// plays for the turntable (WatchingTheOtherArm, optimal_policy.h): the seed
// policy's gripper comes down to the blocks 0.74 s into this seed, and red
// goes for them then (its first skill an interception, blocked by the
// forecast; at 0.76 s the match plan chooses a static); the parker's
// dips to them on its way in (0.52 s), and red then starts on its statics;
// an arm that never moves is waited for 0.3 s. (Against the proximity
// veto's policy, which went for its statics first, red raced for the
// table at 0.66 s, once that arm had come down to its statics.)
TEST(Match, OptimalWaitsToSeeWhetherTheOtherArmRaces) {
  const auto first_skill = [](PolicyKind blue) {
    MatchOptions o;
    o.seed = 115;
    o.red = PolicyKind::kOptimal;
    o.blue = blue;
    o.duration_s = 4.0;
    const MatchResult r = PlayMatch(o);
    EXPECT_FALSE(r.red.stats.skills.empty());
    return r.red.stats.skills.empty() ? control::SkillRecord{} : r.red.stats.skills.front();
  };
  const control::SkillRecord seed = first_skill(PolicyKind::kSeed);
  EXPECT_EQ(seed.skill, "intercept");
  EXPECT_NEAR(seed.t_start_s, 0.74, 0.021);
  const control::SkillRecord parker = first_skill(PolicyKind::kParker);
  EXPECT_EQ(parker.skill, "top_pick");
  EXPECT_NEAR(parker.t_start_s, 0.52, 0.021);
  const control::SkillRecord none = first_skill(PolicyKind::kNone);
  EXPECT_EQ(none.skill, "top_pick");
  EXPECT_NEAR(none.t_start_s, 0.3, 0.021);
}

// Two arms on the optimal policy's rules from a mirror-symmetric start
// (seed 107: the statics done at the same tick) set off for the table
// together, and each gave its approach up on seeing the other come (at
// 5.24 and again at 6.20 s, before blue_gives_way_s). Blue gives red the
// right of way: red's interception goes on to its lift, and neither arm
// gives an approach up. (Since the window rule, a3e880c, red sets off
// after its first static, at 2.56 s, the other arm away for the first
// time; blue 0.3 s later.)
TEST(Match, OptimalAgainstItselfBlueGivesRedTheTable) {
  MatchOptions o;
  o.seed = 107;
  o.red = PolicyKind::kOptimal;
  o.blue = PolicyKind::kOptimal;
  o.sensing = sim::SensingConfig::Exact();
  o.duration_s = 8.0;
  const MatchResult r = PlayMatch(o);
  const auto first_intercept = [](const control::PolicyStatistics& s) {
    for (const control::SkillRecord& k : s.skills) {
      if (k.skill == "intercept") return k;
    }
    return control::SkillRecord{};
  };
  const control::SkillRecord red = first_intercept(r.red.stats);
  const control::SkillRecord blue = first_intercept(r.blue.stats);
  EXPECT_EQ(red.skill, "intercept");
  EXPECT_NEAR(red.t_start_s, 2.56, 0.021);
  EXPECT_TRUE(red.succeeded) << red.failure;
  EXPECT_EQ(blue.skill, "intercept");
  EXPECT_GE(blue.t_start_s, red.t_start_s + 0.3 - 0.021);
  // Every interception red ended was lifted (one may still run at 8 s).
  for (const control::SkillRecord& k : r.red.stats.skills) {
    if (k.skill == "intercept") {
      EXPECT_TRUE(k.succeeded) << k.t_start_s << ": " << k.failure;
    }
  }
  for (const control::PolicyStatistics* s : {&r.red.stats, &r.blue.stats}) {
    for (const control::SkillRecord& k : s->skills) {
      EXPECT_EQ(k.failure.find("cannot keep clear"), std::string::npos)
          << k.skill << " at " << k.t_start_s << ": " << k.failure;
    }
  }
  EXPECT_EQ(ArmContacts(r), 0);
}

// Camera sensing, against the swinger: an interception near the table's
// centre lifted straight up under the swinger's forearm, which came down
// on the wrist held at the lift's top as the carry set off (seed 318: the
// interception from 27.84 s, from 27.72 since the forecast's rest clock,
// contacts at 29.55, 29.80 and 29.88 s; seed
// 303: from 15.76 s, contacts at 17.52 and 17.85 s). The lift now keeps
// clear of the forecast to 0.3 s past its end
// (InterceptOptions::lift_clear_hold_s), pulled back towards the own base
// as far as it must (318), or, no pull clear, the pull that meets it last
// (303: 8 cm, the forecast met 0.3 s later than straight up, time for the
// carry to go round). The block is lifted and placed; the arms do not touch.
// (Still the story with the rest clock mended: the lift made blind to the
// forecast, the same matches have 3 and 2 arm contacts.)
TEST(Match, OptimalForecastLiftsOutFromUnderTheSwingersForearm) {
  struct Case {
    std::uint64_t seed;
    double t_intercept_s;
    double duration_s;
  };
  for (const Case& c : {Case{318, 27.72, 32.5}, Case{303, 15.76, 19.5}}) {
    MatchOptions o;
    o.seed = c.seed;
    o.red = PolicyKind::kOptimal;
    o.blue = PolicyKind::kSwinger;
    o.sensing = sim::SensingConfig::Camera();
    o.duration_s = c.duration_s;
    const MatchResult r = PlayMatch(o);
    const control::SkillRecord* lift = nullptr;
    const control::SkillRecord* place = nullptr;
    for (const control::SkillRecord& k : r.red.stats.skills) {
      if (k.skill == "intercept" && k.succeeded && std::abs(k.t_start_s - c.t_intercept_s) < 0.021)
        lift = &k;
      if (lift != nullptr && place == nullptr && &k != lift && k.skill == "place") place = &k;
    }
    ASSERT_NE(lift, nullptr) << "seed " << c.seed;
    ASSERT_NE(place, nullptr) << "seed " << c.seed;
    EXPECT_TRUE(place->succeeded) << "seed " << c.seed << ": " << place->failure;
    EXPECT_EQ(ArmContacts(r), 0) << "seed " << c.seed;
  }
}

// A block dropped on the way to the tower is one drop: the place skill
// counted it, and the policy again as the place ended without letting go
// (seed 226, camera, against the swinger: struck at 38.5 s, "drops 2").
TEST(Match, ABlockDroppedOnTheWayIsCountedOnce) {
  MatchOptions o;
  o.seed = 226;
  o.red = PolicyKind::kOptimal;
  o.blue = PolicyKind::kSwinger;
  o.sensing = sim::SensingConfig::Camera();
  o.duration_s = 39.0;
  const MatchResult r = PlayMatch(o);
  int dropped = 0;
  for (const control::SkillRecord& k : r.red.stats.skills) {
    dropped += k.skill == "place" && k.failure == "dropped on the way to the tower";
  }
  EXPECT_EQ(dropped, 1);
  EXPECT_EQ(r.red.stats.drops, dropped);
  EXPECT_EQ(r.red.world.drops, 1) << "the world saw it fall";
}

// A carry in the stacking grip (the tower tall) cannot be planned round
// the forecast (the planner starts and ends gripper down): seed 212
// against the swinger, red's interception of cube_dynamic5 lifts at 44.36
// s into the swinger's path. Its closed-form carry to the tower is struck
// at 44.54 s and the block dropped when the point on the way is left out
// (a temporary build of c8fbfba without it; seed 201 played the scene
// until c8fbfba's raise changed that match). The carry goes back first, with the grip
// as it is (gripper down, from the interception), to a point clear of the
// forecast (PlaceOptions::via_back_m), and sets off from there: the block
// is placed and the arms do not touch.
TEST(Match, OptimalForecastCarriesInTheStackingGripBackOutOfTheSwingersWay) {
  MatchOptions o;
  o.seed = 212;
  o.red = PolicyKind::kOptimal;
  o.blue = PolicyKind::kSwinger;
  const MatchResult r = PlayMatch(o);
  const control::SkillRecord* place = nullptr;
  for (const control::SkillRecord& k : r.red.stats.skills) {
    if (k.skill == "place" && k.t_start_s > 44.0 && place == nullptr) place = &k;
  }
  ASSERT_NE(place, nullptr);
  EXPECT_NEAR(place->t_start_s, 44.36, 0.021);
  EXPECT_EQ(place->target, "cube_dynamic5");
  EXPECT_TRUE(place->succeeded) << place->failure;
  for (const sim::SimEvent& e : r.events) {
    EXPECT_FALSE(e.kind == sim::SimEventKind::kArmContact && e.t_s > 44.0) << "at " << e.t_s;
  }
}

TEST(Match, OptimalAgainstSeedBothPlayAndTheSameSeedGivesTheSameMatch) {
  const MatchResult a =
      Play(103, PolicyKind::kOptimal, PolicyKind::kSeed, sim::SensingConfig::Exact());
  const MatchResult b =
      Play(103, PolicyKind::kOptimal, PolicyKind::kSeed, sim::SensingConfig::Exact());
  for (const MatchResult* r : {&a, &b}) {
    EXPECT_GE(r->score.red.num_blocks, 4);
    EXPECT_GE(r->score.blue.num_blocks, 2);
    EXPECT_EQ(r->red.stats.safe_holds + r->blue.stats.safe_holds, 0);
    for (const PolicyStatistics* s : {&r->red.stats, &r->blue.stats}) {
      EXPECT_LE(s->interceptions_closed, s->interceptions_attempted);
      EXPECT_LE(s->interceptions_succeeded, s->interceptions_closed);
    }
  }
  // Bit for bit: every block's final pose, every event.
  ASSERT_EQ(a.final_blocks.size(), b.final_blocks.size());
  for (std::size_t i = 0; i < a.final_blocks.size(); ++i) {
    EXPECT_EQ(a.final_blocks[i].X_WB.matrix(), b.final_blocks[i].X_WB.matrix())
        << a.final_blocks[i].name;
  }
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    EXPECT_EQ(a.events[i].t_s, b.events[i].t_s);
    EXPECT_EQ(a.events[i].block, b.events[i].block);
  }
  EXPECT_EQ(a.score.red.score, b.score.red.score);
  EXPECT_EQ(a.score.blue.score, b.score.blue.score);
}

}  // namespace
}  // namespace lynxstack::match
