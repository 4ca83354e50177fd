#pragma once

// CompareMatrices(a, b, tol): an AssertionResult that, on failure, prints both
// matrices and the worst entry (after Drake's CompareMatrices).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <sstream>

namespace lynxstack::test {

template <typename DerivedA, typename DerivedB>
::testing::AssertionResult CompareMatrices(const Eigen::MatrixBase<DerivedA>& a,
                                           const Eigen::MatrixBase<DerivedB>& b, double tolerance) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) {
    return ::testing::AssertionFailure() << "size mismatch: " << a.rows() << "x" << a.cols()
                                         << " vs " << b.rows() << "x" << b.cols();
  }
  double worst = 0.0;
  Eigen::Index wr = 0, wc = 0;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      const double diff = std::abs(double(a(r, c)) - double(b(r, c)));
      if (!(diff <= worst)) {  // also catches NaN
        worst = diff;
        wr = r;
        wc = c;
      }
    }
  }
  if (worst <= tolerance) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out.precision(17);
  out << "worst entry (" << wr << ", " << wc << "): " << a(wr, wc) << " vs " << b(wr, wc)
      << ", |diff| = " << worst << " > " << tolerance << "\n"
      << "a =\n"
      << a << "\nb =\n"
      << b;
  return ::testing::AssertionFailure() << out.str();
}

}  // namespace lynxstack::test
