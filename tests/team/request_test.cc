// The team channel's request parser (team/request.h): every op it knows,
// and a one-line reason for everything else.

#include "lynxstack/team/request.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lynxstack::team {
namespace {

Request Parsed(const std::string& line) {
  Request r;
  std::string why;
  EXPECT_TRUE(ParseRequest(line, &r, &why)) << line << ": " << why;
  return r;
}

std::string Rejected(const std::string& line) {
  Request r;
  std::string why;
  EXPECT_FALSE(ParseRequest(line, &r, &why)) << line;
  EXPECT_FALSE(why.empty());
  EXPECT_EQ(why.find('\n'), std::string::npos);
  return why;
}

TEST(TeamRequest, EveryOpByItsName) {
  for (int i = 0; i < kNumOps; ++i) {
    const Op op = Op(i);
    std::string line = std::string("{\"op\": \"") + ToString(op) + "\"";
    if (op == Op::kHello || op == Op::kArm) line += ", \"color\": \"blue\"";
    if (op == Op::kSetPos || op == Op::kCommand || op == Op::kSetVel) {
      line += ", \"q\": [0, 1, 2, 3, 4, 5]";
    }
    if (op == Op::kSleep) line += ", \"s\": 0.02";
    if (op == Op::kError) line += ", \"text\": \"ValueError: x\"";
    EXPECT_EQ(Parsed(line + "}").op, op) << line;
  }
}

TEST(TeamRequest, VectorsAndTheirNulls) {
  const Request r = Parsed(R"({"op": "set_pos", "q": [0.5, -1, 2e-3, 0, null, 30]})");
  EXPECT_EQ(r.q[0], 0.5);
  EXPECT_EQ(r.q[1], -1.0);
  EXPECT_EQ(r.q[2], 2e-3);
  EXPECT_TRUE(std::isnan(r.q[4])) << "null is the stand-ins' non-finite";
  EXPECT_EQ(r.q[5], 30.0);
  EXPECT_NE(Rejected(R"({"op": "command", "q": [1, 2, 3]})").find("6 numbers"), std::string::npos);
  EXPECT_NE(Rejected(R"({"op": "command", "q": [1, 2, 3, 4, 5, "6"]})").find("[5]"),
            std::string::npos);
  EXPECT_NE(Rejected(R"({"op": "set_vel"})").find("no \"q\""), std::string::npos);
}

TEST(TeamRequest, SleepAndColourAndText) {
  EXPECT_EQ(Parsed(R"({"op": "sleep", "s": 1.5})").seconds, 1.5);
  Rejected(R"({"op": "sleep", "s": -0.1})");
  Rejected(R"({"op": "sleep", "s": "1"})");
  Rejected(R"({"op": "sleep"})");
  EXPECT_EQ(Parsed(R"({"op": "arm", "color": "red"})").text, "red");
  Rejected(R"({"op": "arm", "color": "green"})");
  Rejected(R"({"op": "hello"})");
  const std::string long_text(2000, 'x');
  EXPECT_EQ(Parsed(R"({"op": "error", "text": ")" + long_text + "\"}").text.size(), 500u);
}

TEST(TeamRequest, AnyRequestMayCarryACountOfRaggedArrays) {
  EXPECT_EQ(Parsed(R"({"op": "time", "ragged_arrays": 7})").ragged_arrays, 7);
  EXPECT_EQ(Parsed(R"({"op": "sleep", "s": 1, "ragged_arrays": 0})").ragged_arrays, 0);
  EXPECT_FALSE(Parsed(R"({"op": "time"})").ragged_arrays.has_value());
  for (const char* bad :
       {R"({"op": "time", "ragged_arrays": -1})", R"({"op": "time", "ragged_arrays": 1.5})",
        R"({"op": "time", "ragged_arrays": "2"})", R"({"op": "time", "ragged_arrays": 1e12})",
        R"({"op": "time", "ragged_arrays": 3000000000})"}) {
    EXPECT_NE(Rejected(bad).find("ragged_arrays"), std::string::npos) << bad;
  }
}

TEST(TeamRequest, NotARequest) {
  EXPECT_EQ(Rejected("set_pos 1 2 3"), "not JSON");
  EXPECT_EQ(Rejected("[1, 2]"), "not a JSON object");
  EXPECT_EQ(Rejected(R"({"q": [1]})"), "no \"op\" string");
  EXPECT_EQ(Rejected(R"({"op": "fly"})"), "unknown op \"fly\"");
  // Found by fuzz_team_request (CI run 14): the reason stays one line.
  EXPECT_EQ(Rejected(R"({"op": "comm\nd", "q": [1, 2]})"), R"(unknown op "comm\nd")");
  EXPECT_EQ(Rejected(R"({"op": "command", "q": [NaN, 0, 0, 0, 0, 0]})"), "not JSON");
  EXPECT_NE(Rejected(std::string(kMaxRequestBytes + 1, ' ')).find("bytes"), std::string::npos);
  Rejected("");
}

}  // namespace
}  // namespace lynxstack::team
