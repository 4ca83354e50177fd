#pragma once

// JSON renderings of the library's values, as the command prints them and
// the Python package returns them (one conversion for both).

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>
#include <vector>

#include "lynxstack/core/referee.h"

namespace lynxstack::api {

nlohmann::ordered_json ToJson(const Eigen::VectorXd& v);
// Row-major nested arrays.
nlohmann::ordered_json ToJson(const Eigen::MatrixXd& M);
// {"p": [x, y, z], "R": [[...], [...], [...]]}
nlohmann::ordered_json PoseToJson(const Eigen::Isometry3d& X);
// {"red": {...}, "blue": {...}, "winner": ..., "tiebreak": ..., "rule": ...}
nlohmann::ordered_json MatchScoreToJson(const MatchScore& score);

// The q-quantile of v by linear interpolation (0 if empty).
double Quantile(std::vector<double> v, double q);

// The sum of v (0 if empty).
double Total(const std::vector<double>& v);

}  // namespace lynxstack::api
