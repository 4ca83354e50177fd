#include "lynxstack/core/referee.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lynxstack/core/geometry.h"

namespace lynxstack {
namespace {

// The k-th layer (1-based) of a tower on `team`'s goal, white face up or on
// a side, its centre offset horizontally by dxy (m).
BlockState Layer(const std::string& name, Team team, int k, bool white_up,
                 Eigen::Vector2d dxy = Eigen::Vector2d::Zero()) {
  const Eigen::Vector3d top = FindPlatform(PlatformKind::kGoal, team).top_center_W;
  const Eigen::Vector3d p(top.x() + dxy.x(), top.y() + dxy.y(), top.z() + 0.01 + 0.02 * (k - 1));
  return {name, MakePose(white_up ? Eigen::Matrix3d::Identity() : RotX(M_PI / 2), p)};
}

BlockState At(const std::string& name, const Eigen::Vector3d& p_mm, bool white_up = false) {
  return {name, MakePose(white_up ? Eigen::Matrix3d::Identity() : RotX(M_PI), p_mm * 1e-3)};
}

TEST(Referee, HandoutWorkedValues) {
  // One static block alone: V (1 + 10/10 + 0) = 2.
  MatchScore m = ScoreMatch({Layer("cube_static1", Team::kBlue, 1, false)});
  EXPECT_EQ(m.blue.score, 2);
  EXPECT_EQ(m.red.score, 0);
  EXPECT_EQ(m.winner, Winner::kBlue);
  EXPECT_EQ(m.decided_by, DecidedBy::kScore);

  // A dynamic block on a static block, both white up: 3 + 15 = 18.
  m = ScoreMatch(
      {Layer("cube_static2", Team::kRed, 1, true), Layer("cube_dynamic1", Team::kRed, 2, true)});
  EXPECT_EQ(m.red.score, 18);
  EXPECT_EQ(m.blocks[0].points, 3);
  EXPECT_EQ(m.blocks[1].points, 15);
  EXPECT_EQ(m.blocks[1].altitude_mm, 30);

  // The maximum: 4 statics at the bottom, 5 dynamics above, all white up.
  std::vector<BlockState> tower;
  for (int k = 1; k <= 4; ++k) {
    tower.push_back(Layer(BlockName(BlockKind::kStatic, 2 * k - 1), Team::kBlue, k, true));
  }
  for (int k = 5; k <= 9; ++k) {
    tower.push_back(Layer(BlockName(BlockKind::kDynamic, k - 4), Team::kBlue, k, true));
  }
  m = ScoreMatch(tower);
  EXPECT_EQ(m.blue.score, 249);
  EXPECT_EQ(m.blue.max_altitude_mm, 170);
  EXPECT_EQ(m.blue.num_dynamic, 5);
  EXPECT_EQ(m.blue.side_bonus_sum, 9);
  // The k-th layer scores V (2k + S).
  for (int k = 1; k <= 9; ++k) {
    EXPECT_EQ(m.blocks[k - 1].points, (k <= 4 ? 1 : 3) * (2 * k + 1)) << "layer " << k;
  }
}

TEST(Referee, MirroredLayoutsScoreIdentically) {
  // Every layout mirrored to the other side (rotation by pi about world z)
  // scores the same for the other team.
  const Eigen::Isometry3d X_mirror = MakePose(RotZ(M_PI), Eigen::Vector3d::Zero());
  const std::vector<BlockState> blue = {
      Layer("cube_static1", Team::kBlue, 1, true), Layer("cube_static3", Team::kBlue, 2, false),
      Layer("cube_dynamic2", Team::kBlue, 3, true, {0.004, -0.003}),
      Layer("cube_dynamic4", Team::kBlue, 1, false, {0.03, 0.03})};
  std::vector<BlockState> red;
  for (const BlockState& b : blue) red.push_back({b.name, X_mirror * b.X_WB});
  const MatchScore mb = ScoreMatch(blue), mr = ScoreMatch(red);
  EXPECT_GT(mb.blue.score, 0);
  EXPECT_EQ(mb.blue.score, mr.red.score);
  EXPECT_EQ(mb.blue.max_altitude_mm, mr.red.max_altitude_mm);
  EXPECT_EQ(mb.blue.num_dynamic, mr.red.num_dynamic);
  EXPECT_EQ(mb.blue.side_bonus_sum, mr.red.side_bonus_sum);
  EXPECT_EQ(mb.red.score, 0);
  EXPECT_EQ(mr.blue.score, 0);
}

TEST(Referee, AltitudeRoundsHalfAwayFromZero) {
  // (z - 40) / 10 = 0.5 rounds to 1; just below it rounds to 0.
  EXPECT_EQ(ScoreBlock(At("cube_static1", {100, 500, 45.0})).altitude_mm, 10);
  EXPECT_EQ(ScoreBlock(At("cube_static1", {100, 500, 44.999})).altitude_mm, 0);
  EXPECT_EQ(ScoreBlock(At("cube_static1", {100, 500, 55.0})).altitude_mm, 20);
  EXPECT_EQ(ScoreBlock(At("cube_static1", {100, 500, 35.0})).altitude_mm, -10);
}

// A state file may put a block anywhere finite (the fuzzer found 8.4e8 m
// up, which overflowed the int the layer count was cast to): far heights
// are held at a million layers, either way.
TEST(Referee, FarHeightsScoreWithoutOverflow) {
  const BlockScore up = ScoreBlock(At("cube_dynamic1", {100, 500, 8.35939e11}));
  EXPECT_EQ(up.altitude_mm, 10000000);
  EXPECT_EQ(up.points, 3 * (1 + 1000000));
  EXPECT_EQ(ScoreBlock(At("cube_static1", {100, 500, -1e300})).altitude_mm, -10000000);
}

TEST(Referee, GoalBoxesAreStrict) {
  EXPECT_EQ(ScoreMatch({At("cube_static1", {50.0, 500, 50})}).blue.score, 0);
  EXPECT_GT(ScoreMatch({At("cube_static1", {50.001, 500, 50})}).blue.score, 0);
  EXPECT_EQ(ScoreMatch({At("cube_static1", {100, 550.0, 50})}).blue.score, 0);
  EXPECT_EQ(ScoreMatch({At("cube_static1", {100, 500, 40.0})}).blue.score, 0);
  EXPECT_EQ(ScoreMatch({At("cube_static1", {-100, -500, 50})}).red.score, 2);
  EXPECT_EQ(ScoreMatch({At("cube_static1", {-150.0, -500, 50})}).red.score, 0);
  // A static block scores for whichever goal it is in, whoever owns it.
  EXPECT_EQ(ScoreMatch({At("cube_static2", {100, 500, 50})}).blue.score, 2);
}

TEST(Referee, SideBonusNeedsWhiteFaceWithinAcosPointNine) {
  const Eigen::Vector3d p(0.1, 0.5, 0.05);
  // Tilted by 25 degrees: cos = 0.906 > 0.9, bonus; 26 degrees: 0.899, none.
  EXPECT_EQ(ScoreBlock({"cube_static1", MakePose(RotX(25 * M_PI / 180), p)}).side_bonus, 1);
  EXPECT_EQ(ScoreBlock({"cube_static1", MakePose(RotX(26 * M_PI / 180), p)}).side_bonus, 0);
  EXPECT_EQ(ScoreBlock({"cube_static1", MakePose(RotX(M_PI), p)}).side_bonus, 0);
}

TEST(Referee, TieBreaksInOrder) {
  // Equal scores, different max altitude: a 2-block static tower (2 + 4 = 6)
  // against three single statics (2 + 2 + 2 = 6) side by side.
  MatchScore m = ScoreMatch({Layer("cube_static1", Team::kBlue, 1, false),
                             Layer("cube_static3", Team::kBlue, 2, false),
                             Layer("cube_static2", Team::kRed, 1, false, {-0.03, 0}),
                             Layer("cube_static4", Team::kRed, 1, false, {0.0, 0}),
                             Layer("cube_static6", Team::kRed, 1, false, {0.03, 0})});
  EXPECT_EQ(m.red.score, 6);
  EXPECT_EQ(m.blue.score, 6);
  EXPECT_EQ(m.winner, Winner::kBlue);
  EXPECT_EQ(m.decided_by, DecidedBy::kMaxAltitude);

  // Equal score and altitude, more dynamic blocks: one dynamic single (3 *
  // 2 = 6) against three static singles (6).
  m = ScoreMatch({Layer("cube_dynamic1", Team::kRed, 1, false),
                  Layer("cube_static1", Team::kBlue, 1, false, {-0.03, 0}),
                  Layer("cube_static3", Team::kBlue, 1, false, {0.0, 0}),
                  Layer("cube_static5", Team::kBlue, 1, false, {0.03, 0})});
  EXPECT_EQ(m.red.score, m.blue.score);
  EXPECT_EQ(m.winner, Winner::kRed);
  EXPECT_EQ(m.decided_by, DecidedBy::kNumDynamic);

  // Equal score, altitude and dynamics, more side bonuses: red has two
  // white-up static singles (3 + 3 = 6, bonuses 2), blue three plain static
  // singles (2 + 2 + 2 = 6, bonuses 0).
  m = ScoreMatch({Layer("cube_static2", Team::kRed, 1, true, {-0.02, 0}),
                  Layer("cube_static4", Team::kRed, 1, true, {0.02, 0}),
                  Layer("cube_static1", Team::kBlue, 1, false, {-0.03, 0}),
                  Layer("cube_static3", Team::kBlue, 1, false, {0.0, 0}),
                  Layer("cube_static5", Team::kBlue, 1, false, {0.03, 0})});
  EXPECT_EQ(m.red.score, 6);
  EXPECT_EQ(m.blue.score, 6);
  EXPECT_EQ(m.red.max_altitude_mm, m.blue.max_altitude_mm);
  EXPECT_EQ(m.red.num_dynamic, m.blue.num_dynamic);
  EXPECT_EQ(m.winner, Winner::kRed);
  EXPECT_EQ(m.decided_by, DecidedBy::kSideBonusSum);

  // Everything equal: a strict tie (also the empty state, as in the course).
  m = ScoreMatch(
      {Layer("cube_static1", Team::kBlue, 1, true), Layer("cube_static2", Team::kRed, 1, true)});
  EXPECT_EQ(m.winner, Winner::kTie);
  EXPECT_EQ(m.decided_by, DecidedBy::kTie);
  EXPECT_EQ(ScoreMatch({}).winner, Winner::kTie);
}

TEST(Referee, SupportedRuleRejectsHeldAndFloatingBlocks) {
  // A two-block tower plus a block "held" 60 mm above the goal.
  const std::vector<BlockState> blocks = {
      Layer("cube_static1", Team::kBlue, 1, false),
      Layer("cube_static3", Team::kBlue, 2, false, {0.003, 0.002}),
      Layer("cube_dynamic1", Team::kBlue, 1, false, {0.03, 0.03})};
  std::vector<BlockState> with_held = blocks;
  with_held.push_back(At("cube_dynamic2", {70, 470, 100}));
  const MatchScore code = ScoreMatch(with_held);
  RefereeOptions supported;
  supported.rule = ScoringRule::kSupported;
  const MatchScore handout = ScoreMatch(with_held, supported);
  EXPECT_EQ(code.blue.score, ScoreMatch(blocks).blue.score + ScoreBlock(with_held[3]).points);
  EXPECT_EQ(handout.blue.score, ScoreMatch(blocks).blue.score);
  EXPECT_TRUE(handout.blocks[0].supported && handout.blocks[1].supported &&
              handout.blocks[2].supported);
  EXPECT_FALSE(handout.blocks[3].supported);
  EXPECT_TRUE(handout.blocks[3].in_goal_box);
  EXPECT_FALSE(handout.blocks[3].scored_for.has_value());

  // A block resting on a block that itself floats is not supported either.
  const MatchScore floating = ScoreMatch(
      {At("cube_static1", {100, 500, 80}), At("cube_static3", {100, 500, 100})}, supported);
  EXPECT_EQ(floating.blue.score, 0);
  // A tilted block on the plate: its lowest corner touches the plate.
  const double h = 0.01 * (std::cos(M_PI / 6) + std::sin(M_PI / 6));
  const BlockState tilted{"cube_static1", MakePose(RotY(M_PI / 6), {0.1, 0.5, 0.04 + h})};
  EXPECT_TRUE(ScoreMatch({tilted}, supported).blocks[0].supported);
}

TEST(Referee, RejectsUnknownAndRepeatedNames) {
  EXPECT_THROW(ScoreMatch({At("cube_static9", {0, 0, 0})}), std::invalid_argument);
  EXPECT_THROW(ScoreMatch({At("cube_static1", {0, 0, 0}), At("cube_static1", {1, 0, 0})}),
               std::invalid_argument);
}

}  // namespace
}  // namespace lynxstack
