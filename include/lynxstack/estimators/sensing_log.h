#pragma once

// Reader of sensing logs (what lynxstack::sim::SensingLogWriter writes):
//   # comment lines, anywhere ("# key=value" ones are kept)
//   t,name,x,y,z,qw,qx,qy,qz          (the header; columns in any order)
//   0.033333,cube_dynamic1,-0.048,-0.036,0.058,0.2287,0.6691,0.2287,-0.6691
// t is the capture time (s), the position is world-frame, the quaternion a
// unit quaternion (w, x, y, z). Everything is checked: a problem that makes
// the log unusable throws SensingLogError, whose what() is one line
// "FILE:LINE: what is wrong"; a problem the fit can live with (a duplicated
// row) is a warning and the row is dropped.

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "lynxstack/core/course_world.h"

namespace lynxstack::estimators {

class SensingLogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SensingLog {
  std::vector<BlockSample> samples;             // in file order, positions in m
  std::map<std::string, std::string> comments;  // "# key=value" lines
  std::vector<std::string> warnings;            // "FILE:LINE: ..."
};

// A sensing log built row by row with the reader's checks: what
// ParseSensingLog does with each row of a file, and what a log from arrays
// does with each sample (the Python package's calibrate). A row is (t,
// name, position in the log's unit, quaternion w, x, y, z): the name is
// trimmed and must not be empty; the quaternion must be unit within 1e-3
// (it is normalised); a block's times must not go backwards
// (SensingLogError "SOURCE:ROW: what is wrong"); a repeat of a block's last
// time is a warning, and dropped. (The numbers' own checks, finite and
// well formed, are the caller's: the file reader's, or the arrays'.)
class SensingLogRows {
 public:
  SensingLogRows(std::string source, double length_scale);
  void Add(int row, double t, const std::string& name, const Eigen::Vector3d& p,
           const Eigen::Vector4d& q_wxyz);
  SensingLog& log() { return log_; }
  SensingLog Take() { return std::move(log_); }

 private:
  struct Last {
    double t;
    int row;
  };
  std::string source_;
  double length_scale_;
  std::map<std::string, Last> last_;
  SensingLog log_;
};

// `length_scale` converts the file's positions to metres (1 for m, 1e-3 for
// mm). A quaternion is accepted if its norm is within 1e-3 of 1, then
// normalised.
SensingLog ParseSensingLog(const std::string& text, const std::string& source,
                           double length_scale = 1.0);
SensingLog ReadSensingLog(const std::string& path, double length_scale = 1.0);

}  // namespace lynxstack::estimators
