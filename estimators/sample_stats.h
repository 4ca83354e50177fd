#pragma once

// Small robust statistics over a block's samples, shared by the offline fit
// and the online tracker.

#include <vector>

namespace lynxstack::estimators::internal {

// The upper median (the element at index n/2 in sorted order); 0 if empty.
double Median(std::vector<double> v);

// The circular mean of angles of period 2 pi / k (k = 1 for phases, k = 4
// for cube yaws), in (-pi/k, pi/k].
double CircularMean(const std::vector<double>& angles_rad, double k);

// The least-squares slope of y against t; 0 if t does not vary.
double Slope(const std::vector<double>& t, const std::vector<double>& y);

// A sequence of cube yaws (modulo pi/2) made continuous: each step is
// wrapped to a quarter turn, so the sampling must be fast enough that a
// block turns by less than pi/4 between samples.
std::vector<double> UnwrapQuarterTurns(const std::vector<double>& yaw_rad);

}  // namespace lynxstack::estimators::internal
