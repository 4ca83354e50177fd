// Each team's statistics as the world saw them (world_statistics.h), in
// seeded matches: the sweeper lifts nothing, and the blocks it sweeps off
// the table are its own to count; its own collisions with the other arm
// are counted for both.

#include "lynxstack/match/world_statistics.h"

#include <gtest/gtest.h>

#include "lynxstack/match/match.h"

namespace lynxstack::match {
namespace {

int EventsOf(const MatchResult& r, sim::SimEventKind kind) {
  int n = 0;
  for (const sim::SimEvent& e : r.events) n += e.kind == kind;
  return n;
}

// Seed 3 against the sweeper (exact sensing): it sweeps three blocks off the
// table, red's seed policy knocks one off in their contacts, and the seed
// policy's five lifts and places are the world's.
TEST(WorldStatistics, TheSweepersBlocksOffTheTableAreItsOwn) {
  MatchOptions o;
  o.seed = 3;
  o.red = control::PolicyKind::kSeed;
  o.blue = control::PolicyKind::kSweeper;
  o.sensing = sim::SensingConfig::Exact();
  const MatchResult r = PlayMatch(o);
  const WorldStatistics& sweeper = r.blue.world;
  EXPECT_EQ(sweeper.grasps, 0);
  EXPECT_EQ(sweeper.goal_places + sweeper.drops, 0);
  EXPECT_GE(sweeper.knocked_out, 2);
  EXPECT_LE(sweeper.knocked_out + r.red.world.knocked_out,
            EventsOf(r, sim::SimEventKind::kOutOfPlay));
  EXPECT_EQ(sweeper.arm_contacts, EventsOf(r, sim::SimEventKind::kArmContact));
  EXPECT_EQ(r.red.world.arm_contacts, sweeper.arm_contacts);
  EXPECT_EQ(r.red.world.grasps, r.red.stats.picks_succeeded + r.red.stats.interceptions_succeeded);
  EXPECT_EQ(int(r.red.world.scoring.size()), r.score.red.num_blocks);
  EXPECT_TRUE(sweeper.scoring.empty());
}

}  // namespace
}  // namespace lynxstack::match
