#include "lynxstack/core/state_file.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "lynxstack/core/block_randomizer.h"
#include "test_utils/compare_matrices.h"

namespace lynxstack {
namespace {

using test::CompareMatrices;

std::string Message(const std::string& text) {
  try {
    ParseStateJson(text, "s.json");
  } catch (const StateFileError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kIdentityPose = "[[1,0,0,100],[0,1,0,500],[0,0,1,50],[0,0,0,1]]";

std::string OneBlock(const std::string& name, const std::string& pose,
                     const std::string& units = "\"mm\"") {
  return "{\"units\": " + units + ", \"blocks\": [{\"name\": \"" + name + "\", \"pose\": " + pose +
         "}]}";
}

TEST(StateFile, RoundTripsInBothUnits) {
  const std::vector<BlockState> blocks = RandomizeBlocks(3);
  for (const LengthUnit unit : {LengthUnit::kMetre, LengthUnit::kMillimetre}) {
    const std::vector<BlockState> back = ParseStateJson(StateToJson(blocks, unit), "mem");
    ASSERT_EQ(back.size(), blocks.size());
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      EXPECT_EQ(back[i].name, blocks[i].name);
      EXPECT_TRUE(CompareMatrices(back[i].X_WB.matrix(), blocks[i].X_WB.matrix(), 1e-15));
    }
  }
}

TEST(StateFile, ReadsMillimetresAndFinalStateWrapper) {
  const std::vector<BlockState> b = ParseStateJson(OneBlock("cube_static1", kIdentityPose), "m");
  EXPECT_TRUE(CompareMatrices(b[0].X_WB.translation(), Eigen::Vector3d(0.1, 0.5, 0.05), 1e-15));
  const std::vector<BlockState> w = ParseStateJson(
      "{\"seed\": 1, \"final_state\": " + OneBlock("cube_static1", kIdentityPose) + "}", "m");
  EXPECT_EQ(w.size(), 1u);
}

TEST(StateFile, EveryBadInputNamesTheProblemAndWhere) {
  EXPECT_EQ(Message("{\"units\": \"mm\",\n \"blocks\": [}"),
            "s.json:2:13: not valid JSON: syntax error while parsing value - unexpected '}'; "
            "expected '[', '{', or a literal");
  EXPECT_NE(Message("").find("s.json:1:1: not valid JSON"), std::string::npos);
  EXPECT_EQ(Message("[1, 2]"), "s.json: top level: must be a JSON object");
  EXPECT_EQ(Message("{\"blocks\": []}"), "s.json: units: missing (\"mm\" or \"m\")");
  EXPECT_EQ(Message("{\"units\": \"cm\", \"blocks\": []}"),
            "s.json: units: must be \"mm\" or \"m\", not \"cm\"");
  EXPECT_EQ(Message("{\"units\": \"m\"}"), "s.json: blocks: missing");
  EXPECT_EQ(Message(OneBlock("cube_static9", kIdentityPose)),
            "s.json: blocks[0].name: unknown block 'cube_static9' (expected cube_static1..8 "
            "or cube_dynamic1..5)");
  EXPECT_EQ(Message("{\"units\": \"m\", \"blocks\": [{\"name\": \"cube_static1\"}]}"),
            "s.json: blocks[0].pose: missing");
  EXPECT_EQ(Message(OneBlock("cube_static1", "[[1,0,0,0],[0,1,0,0],[0,0,1,0]]")),
            "s.json: blocks[0].pose: must be a 4x4 array");
  EXPECT_EQ(Message(OneBlock("cube_static1", "[[1,0,0,0],[0,1,0,0],[0,0,1,\"x\"],[0,0,0,1]]")),
            "s.json: blocks[0].pose[2][3]: not a number");
  EXPECT_EQ(Message(OneBlock("cube_static1", "[[1,0,0,1e999],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")),
            "s.json:1:69: number out of range: 1e999");
  EXPECT_EQ(Message(OneBlock("cube_static1", "[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,1,1]]")),
            "s.json: blocks[0].pose[3]: last row must be [0, 0, 0, 1]");
  EXPECT_EQ(Message(OneBlock("cube_static1", "[[1,0.1,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")),
            "s.json: blocks[0].pose: rotation is not orthonormal (max |R^T R - I| = 0.1)");
  EXPECT_EQ(Message(OneBlock("cube_static1", "[[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]")),
            "s.json: blocks[0].pose: rotation is a reflection (det < 0)");
  const std::string two =
      "{\"units\": \"mm\", \"blocks\": [{\"name\": \"cube_dynamic1\", \"pose\": " +
      std::string(kIdentityPose) + "}, {\"name\": \"cube_dynamic1\", \"pose\": " + kIdentityPose +
      "}]}";
  EXPECT_EQ(Message(two), "s.json: blocks[1].name: block 'cube_dynamic1' repeated");
  // NaN is not JSON: a syntax error with its line and column.
  EXPECT_NE(Message(OneBlock("cube_static1", "[[NaN,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]"))
                .find("s.json:1:"),
            std::string::npos);
}

TEST(StateFile, AcceptsRotationsRoundedToFourDecimals) {
  // Rz(0.3) rounded to 4 decimals.
  const std::string pose = "[[0.9553,-0.2955,0,0],[0.2955,0.9553,0,0],[0,0,1,0],[0,0,0,1]]";
  const std::vector<BlockState> b = ParseStateJson(OneBlock("cube_static1", pose), "m");
  EXPECT_LT((b[0].X_WB.linear().transpose() * b[0].X_WB.linear() - Eigen::Matrix3d::Identity())
                .cwiseAbs()
                .maxCoeff(),
            1e-14);
}

TEST(StateFile, MissingFileIsAnError) {
  EXPECT_THROW(ReadStateFile("/nonexistent/dir/state.json"), StateFileError);
}

}  // namespace
}  // namespace lynxstack
