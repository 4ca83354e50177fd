#include "lynxstack/estimators/sensing_log.h"

#include <Eigen/Geometry>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace lynxstack::estimators {
namespace {

const std::array<const char*, 9> kColumns = {"t", "name", "x", "y", "z", "qw", "qx", "qy", "qz"};

std::string Trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

}  // namespace

SensingLogRows::SensingLogRows(std::string source, double length_scale)
    : source_(std::move(source)), length_scale_(length_scale) {}

void SensingLogRows::Add(int row, double t, const std::string& name_given, const Eigen::Vector3d& p,
                         const Eigen::Vector4d& q_wxyz) {
  const auto fail = [this](int n, const std::string& what) -> SensingLogError {
    return SensingLogError(source_ + ":" + std::to_string(n) + ": " + what);
  };
  const std::string name = Trim(name_given);
  if (name.empty()) throw fail(row, "field 'name': empty");
  Eigen::Quaterniond q(q_wxyz[0], q_wxyz[1], q_wxyz[2], q_wxyz[3]);
  const double norm = q.norm();
  if (std::abs(norm - 1.0) > 1e-3) {
    char m[96];
    std::snprintf(m, sizeof m, "quaternion is not a unit quaternion (norm %.6g)", norm);
    throw fail(row, m);
  }
  q.normalize();
  const auto it = last_.find(name);
  if (it != last_.end()) {
    if (t < it->second.t) {
      char m[160];
      std::snprintf(m, sizeof m, "time goes backwards for %s: t = %.9g after t = %.9g on line %d",
                    name.c_str(), t, it->second.t, it->second.row);
      throw fail(row, m);
    }
    if (t == it->second.t) {
      log_.warnings.push_back(source_ + ":" + std::to_string(row) + ": duplicate of line " +
                              std::to_string(it->second.row) + " (" + name +
                              " at the same time); ignored");
      return;
    }
  }
  last_[name] = {t, row};
  BlockSample s;
  s.name = name;
  s.capture_time_s = t;
  s.X_WB.linear() = q.toRotationMatrix();
  s.X_WB.translation() = p * length_scale_;
  log_.samples.push_back(s);
}

SensingLog ParseSensingLog(const std::string& text, const std::string& source,
                           double length_scale) {
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  std::array<int, 9> column_of{};  // column index of each of kColumns
  bool have_header = false;
  SensingLogRows rows(source, length_scale);
  const auto fail = [&source](int n, const std::string& what) -> SensingLogError {
    return SensingLogError(source + ":" + std::to_string(n) + ": " + what);
  };
  while (std::getline(in, line)) {
    ++line_number;
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (trimmed[0] == '#') {
      const std::string body = Trim(trimmed.substr(1));
      const std::size_t eq = body.find('=');
      if (eq != std::string::npos && body.find(' ') > eq) {
        rows.log().comments[body.substr(0, eq)] = body.substr(eq + 1);
      }
      continue;
    }
    const std::vector<std::string> fields = Split(trimmed);
    if (!have_header) {
      column_of.fill(-1);
      for (std::size_t c = 0; c < fields.size(); ++c) {
        int which = -1;
        for (std::size_t k = 0; k < kColumns.size(); ++k) {
          if (fields[c] == kColumns[k]) which = int(k);
        }
        if (which < 0) {
          throw fail(line_number, "header: unknown column '" + fields[c] +
                                      "' (expected t,name,x,y,z,qw,qx,qy,qz)");
        }
        if (column_of[std::size_t(which)] >= 0) {
          throw fail(line_number, "header: column '" + fields[c] + "' repeated");
        }
        column_of[std::size_t(which)] = int(c);
      }
      for (std::size_t k = 0; k < kColumns.size(); ++k) {
        if (column_of[k] < 0) {
          throw fail(line_number, std::string("header: missing column '") + kColumns[k] +
                                      "' (expected t,name,x,y,z,qw,qx,qy,qz)");
        }
      }
      have_header = true;
      continue;
    }
    if (fields.size() != kColumns.size()) {
      throw fail(line_number, "expected 9 fields, found " + std::to_string(fields.size()));
    }
    double v[9] = {};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      if (k == 1) continue;  // name
      const std::string& f = fields[std::size_t(column_of[k])];
      char* end = nullptr;
      errno = 0;
      const double x = std::strtod(f.c_str(), &end);
      if (f.empty() || end != f.c_str() + f.size()) {
        throw fail(line_number,
                   std::string("field '") + kColumns[k] + "': not a number: '" + f + "'");
      }
      if (!std::isfinite(x) || errno == ERANGE) {
        throw fail(line_number,
                   std::string("field '") + kColumns[k] + "': not finite: '" + f + "'");
      }
      v[k] = x;
    }
    rows.Add(line_number, v[0], fields[std::size_t(column_of[1])],
             Eigen::Vector3d(v[2], v[3], v[4]), Eigen::Vector4d(v[5], v[6], v[7], v[8]));
  }
  if (!have_header) {
    throw SensingLogError(source + ":" + std::to_string(std::max(line_number, 1)) +
                          ": empty log: no header line 't,name,x,y,z,qw,qx,qy,qz'");
  }
  return rows.Take();
}

SensingLog ReadSensingLog(const std::string& path, double length_scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SensingLogError(path + ": cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseSensingLog(text.str(), path, length_scale);
}

}  // namespace lynxstack::estimators
