#include "lynxstack/estimators/sensing_log.h"

#include <gtest/gtest.h>

namespace lynxstack::estimators {
namespace {

const char* kHeader = "t,name,x,y,z,qw,qx,qy,qz\n";

std::string Error(const std::string& text) {
  try {
    ParseSensingLog(text, "log.csv");
  } catch (const SensingLogError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(SensingLog, ParsesRowsCommentsAndUnits) {
  const std::string text =
      std::string("# seed=3\n# true_turntable_rate_rad_per_s=0.5\n") +
      "qw,qx,qy,qz,name,t,x,y,z\n" +  // any column order
      "1,0,0,0,cube_dynamic1,0.0,60,0,60\n" + "# a comment between rows\n" +
      "0.7071067811865476,0,0,0.7071067811865476,cube_dynamic1,0.1,59.7,6.0,60\n";
  const SensingLog log = ParseSensingLog(text, "log.csv", 1e-3);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(log.samples[1].name, "cube_dynamic1");
  EXPECT_DOUBLE_EQ(log.samples[1].capture_time_s, 0.1);
  EXPECT_NEAR(log.samples[0].X_WB.translation().x(), 0.060, 1e-15);
  EXPECT_NEAR(log.samples[1].X_WB.linear()(1, 0), 1.0, 1e-12);  // 90 degrees about z
  EXPECT_EQ(log.comments.at("true_turntable_rate_rad_per_s"), "0.5");
  EXPECT_EQ(log.comments.at("seed"), "3");
  EXPECT_TRUE(log.warnings.empty());
}

TEST(SensingLog, EveryBadInputSaysWhatAndWhichLine) {
  const std::string row = "0.0,cube_dynamic1,0.06,0,0.06,1,0,0,0\n";
  EXPECT_EQ(Error(""), "log.csv:1: empty log: no header line 't,name,x,y,z,qw,qx,qy,qz'");
  EXPECT_EQ(Error("# only a comment\n"),
            "log.csv:1: empty log: no header line 't,name,x,y,z,qw,qx,qy,qz'");
  EXPECT_EQ(Error("t,name,x,y,z,qw,qx,qy\n" + row),
            "log.csv:1: header: missing column 'qz' (expected t,name,x,y,z,qw,qx,qy,qz)");
  EXPECT_EQ(Error("t,name,x,y,z,qW,qx,qy,qz\n" + row),
            "log.csv:1: header: unknown column 'qW' (expected t,name,x,y,z,qw,qx,qy,qz)");
  EXPECT_EQ(Error("t,name,x,x,z,qw,qx,qy,qz\n" + row), "log.csv:1: header: column 'x' repeated");
  EXPECT_EQ(Error(kHeader + row + "0.1,cube_dynamic1,abc,0,0.06,1,0,0,0\n"),
            "log.csv:3: field 'x': not a number: 'abc'");
  EXPECT_EQ(Error(kHeader + row + "0.1,cube_dynamic1,0.06,nan,0.06,1,0,0,0\n"),
            "log.csv:3: field 'y': not finite: 'nan'");
  EXPECT_EQ(Error(kHeader + row + "0.1,cube_dynamic1,0.06,0,inf,1,0,0,0\n"),
            "log.csv:3: field 'z': not finite: 'inf'");
  EXPECT_EQ(Error(kHeader + std::string("0.0,cube_dynamic1,0.06,0,0.06,0.5,0,0,0\n")),
            "log.csv:2: quaternion is not a unit quaternion (norm 0.5)");
  EXPECT_EQ(Error(kHeader + row + "0.0,cube_dynamic2,0.06,0,0.06,1,0,0,0\n" +
                  "-0.1,cube_dynamic1,0.06,0,0.06,1,0,0,0\n"),
            "log.csv:4: time goes backwards for cube_dynamic1: t = -0.1 after t = 0 on line 2");
  EXPECT_EQ(Error(kHeader + std::string("0.0,cube_dynamic1,0.06,0,0.06,1,0,0\n")),
            "log.csv:2: expected 9 fields, found 8");
  EXPECT_EQ(Error(kHeader + std::string("0.0,,0.06,0,0.06,1,0,0,0\n")),
            "log.csv:2: field 'name': empty");
  EXPECT_EQ(Error(kHeader + std::string("1e999,cube_dynamic1,0.06,0,0.06,1,0,0,0\n")),
            "log.csv:2: field 't': not finite: '1e999'");
}

TEST(SensingLog, DuplicatedRowIsAWarningAndDropped) {
  const std::string row = "0.0,cube_dynamic1,0.06,0,0.06,1,0,0,0\n";
  const SensingLog log = ParseSensingLog(kHeader + row + row, "log.csv");
  EXPECT_EQ(log.samples.size(), 1u);
  ASSERT_EQ(log.warnings.size(), 1u);
  EXPECT_EQ(log.warnings[0],
            "log.csv:3: duplicate of line 2 (cube_dynamic1 at the same time); ignored");
}

TEST(SensingLog, MissingFile) {
  EXPECT_THROW(ReadSensingLog("/nonexistent/log.csv"), SensingLogError);
}

}  // namespace
}  // namespace lynxstack::estimators
