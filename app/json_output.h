#pragma once

// JSON renderings shared by the subcommands.

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "lynxstack/core/referee.h"

namespace lynxstack::app {

nlohmann::ordered_json ToJson(const Eigen::VectorXd& v);
// Row-major nested arrays.
nlohmann::ordered_json ToJson(const Eigen::MatrixXd& M);
// {"p": [x, y, z], "R": [[...], [...], [...]]}
nlohmann::ordered_json PoseToJson(const Eigen::Isometry3d& X);
// {"red": {...}, "blue": {...}, "winner": ..., "tiebreak": ..., "rule": ...}
nlohmann::ordered_json MatchScoreToJson(const MatchScore& score);

}  // namespace lynxstack::app
