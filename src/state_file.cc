#include "lynxstack/core/state_file.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "lynxstack/core/geometry.h"

namespace lynxstack {
namespace {

using nlohmann::json;

constexpr double kRotationTolerance = 1e-4;

[[noreturn]] void Fail(const std::string& source, const std::string& where,
                       const std::string& what) {
  throw StateFileError(source + ": " + where + ": " + what);
}

// Line and column (1-based) of a byte offset.
std::pair<int, int> LineColumn(const std::string& text, std::size_t byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

Eigen::Isometry3d ParsePose(const json& pose, double scale, const std::string& source,
                            const std::string& where) {
  if (!pose.is_array() || pose.size() != 4) Fail(source, where, "must be a 4x4 array");
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    const json& row = pose[r];
    const std::string row_where = where + "[" + std::to_string(r) + "]";
    if (!row.is_array() || row.size() != 4)
      Fail(source, row_where, "must be an array of 4 numbers");
    for (int c = 0; c < 4; ++c) {
      const std::string entry_where = row_where + "[" + std::to_string(c) + "]";
      if (!row[c].is_number()) Fail(source, entry_where, "not a number");
      const double value = row[c].get<double>();
      if (!std::isfinite(value)) Fail(source, entry_where, "not a finite number");
      M(r, c) = value;
    }
  }
  if ((M.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    Fail(source, where + "[3]", "last row must be [0, 0, 0, 1]");
  }
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  const double error = OrthonormalityError(R);
  if (error > kRotationTolerance) {
    std::ostringstream what;
    what << "rotation is not orthonormal (max |R^T R - I| = " << error << ")";
    Fail(source, where, what.str());
  }
  if (R.determinant() < 0) Fail(source, where, "rotation is a reflection (det < 0)");
  return MakePose(NearestRotation(R), M.topRightCorner<3, 1>() * scale);
}

}  // namespace

std::vector<BlockState> ParseStateJson(const std::string& text, const std::string& source) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    // nlohmann's message is "[json.exception.parse_error.N] parse error at
    // line L, column C: WHAT"; keep WHAT, and say where in our format.
    const std::string message = e.what();
    const std::size_t colon = message.find(": ", message.find("column"));
    const std::string what = colon == std::string::npos ? message : message.substr(colon + 2);
    const auto [line, column] = LineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    throw StateFileError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": not valid JSON: " + what);
  } catch (const json::out_of_range& e) {
    // A number too large for a double: "... number overflow parsing 'TOKEN'".
    const std::string message = e.what();
    const std::size_t quote = message.find('\'');
    const std::string token = quote == std::string::npos
                                  ? std::string()
                                  : message.substr(quote + 1, message.size() - quote - 2);
    const std::size_t at = token.empty() ? std::string::npos : text.find(token);
    const auto [line, column] = LineColumn(text, at == std::string::npos ? 0 : at);
    throw StateFileError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": number out of range: " + token);
  }
  if (doc.is_object() && doc.contains("final_state")) doc = doc["final_state"];
  if (!doc.is_object()) Fail(source, "top level", "must be a JSON object");
  if (!doc.contains("units")) Fail(source, "units", "missing (\"mm\" or \"m\")");
  if (!doc["units"].is_string()) Fail(source, "units", "must be \"mm\" or \"m\"");
  const std::string units = doc["units"].get<std::string>();
  double scale = 0.0;
  if (units == "mm") {
    scale = 1e-3;
  } else if (units == "m") {
    scale = 1.0;
  } else {
    Fail(source, "units", "must be \"mm\" or \"m\", not \"" + units + "\"");
  }
  if (!doc.contains("blocks")) Fail(source, "blocks", "missing");
  const json& blocks_json = doc["blocks"];
  if (!blocks_json.is_array()) Fail(source, "blocks", "must be an array");

  std::vector<BlockState> blocks;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < blocks_json.size(); ++i) {
    const json& b = blocks_json[i];
    const std::string where = "blocks[" + std::to_string(i) + "]";
    if (!b.is_object()) Fail(source, where, "must be an object with \"name\" and \"pose\"");
    if (!b.contains("name")) Fail(source, where + ".name", "missing");
    if (!b["name"].is_string()) Fail(source, where + ".name", "must be a string");
    const std::string name = b["name"].get<std::string>();
    if (!ParseBlockName(name)) {
      Fail(source, where + ".name",
           "unknown block '" + name + "' (expected cube_static1..8 or cube_dynamic1..5)");
    }
    if (!seen.insert(name).second) Fail(source, where + ".name", "block '" + name + "' repeated");
    if (!b.contains("pose")) Fail(source, where + ".pose", "missing");
    blocks.push_back({name, ParsePose(b["pose"], scale, source, where + ".pose")});
  }
  return blocks;
}

std::vector<BlockState> ReadStateFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw StateFileError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw StateFileError(path + ": read error");
  return ParseStateJson(text.str(), path);
}

std::string StateToJson(const std::vector<BlockState>& blocks, LengthUnit unit) {
  const double scale = unit == LengthUnit::kMillimetre ? 1e3 : 1.0;
  json doc;
  doc["units"] = unit == LengthUnit::kMillimetre ? "mm" : "m";
  doc["blocks"] = json::array();
  for (const BlockState& b : blocks) {
    Eigen::Matrix4d M = b.X_WB.matrix();
    M.topRightCorner<3, 1>() *= scale;
    json pose = json::array();
    for (int r = 0; r < 4; ++r) {
      pose.push_back({M(r, 0), M(r, 1), M(r, 2), M(r, 3)});
    }
    doc["blocks"].push_back({{"name", b.name}, {"pose", pose}});
  }
  return doc.dump(2) + "\n";
}

void WriteStateFile(const std::string& path, const std::vector<BlockState>& blocks,
                    LengthUnit unit) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot open for writing");
  out << StateToJson(blocks, unit);
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace lynxstack
