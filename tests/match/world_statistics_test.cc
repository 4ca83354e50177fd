// Each team's statistics as the world saw them (world_statistics.h), in a
// seeded match: the sweeper lifts nothing, and the blocks it sweeps off the
// table are its own to count.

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

// Seed 3 against the sweeper (exact sensing): of the four blocks that fall
// out of play, the sweeper swept three off the table and red's seed policy
// knocked one off in their contacts (replay: each the last arm to touch
// it); the seed policy's five lifts and places are the world's.
TEST(WorldStatistics, TheSweepersBlocksOffTheTableAreItsOwn) {
  MatchOptions o;
  o.seed = 3;
  o.red = control::PolicyKind::kSeed;
  o.blue = control::PolicyKind::kSweeper;
  o.sensing = sim::SensingConfig::Exact();
  const MatchResult r = PlayMatch(o);
  const WorldStatistics& sweeper = r.blue.world;
  EXPECT_EQ(EventsOf(r, sim::SimEventKind::kOutOfPlay), 4);
  EXPECT_EQ(sweeper.knocked_out, 3);
  EXPECT_EQ(r.red.world.knocked_out, 1);
  EXPECT_EQ(sweeper.grasps, 0);
  EXPECT_EQ(sweeper.goal_places + sweeper.drops, 0);
  EXPECT_TRUE(sweeper.scoring.empty());
  EXPECT_EQ(r.red.world.grasps, 5);
  EXPECT_EQ(r.red.world.grasps, r.red.stats.picks_succeeded + r.red.stats.interceptions_succeeded);
  EXPECT_EQ(r.red.world.goal_places, r.red.stats.places_succeeded);
  EXPECT_EQ(int(r.red.world.scoring.size()), r.score.red.num_blocks);
}

}  // namespace
}  // namespace lynxstack::match
