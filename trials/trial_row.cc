#include "lynxstack/trials/trial_row.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <variant>

#include "lynxstack/trials/trial_settings.h"

namespace lynxstack::trials {
namespace {

using OptInt = std::optional<int> TrialRow::*;
using OptDouble = std::optional<double> TrialRow::*;
using OptBool = std::optional<bool> TrialRow::*;

// The optional columns, in order, after the fixed ones (index, seed, test,
// policy, opponent, sensing, status) and before wall_time_s and message.
// The same trial gives the same row in every run but for the last three
// numbers (planner_ms_median, planner_ms_max, wall_time_s): timings.
struct Column {
  const char* name;
  std::variant<OptInt, OptDouble, OptBool> member;
};

const std::vector<Column>& OptionalColumns() {
  static const std::vector<Column> columns = {
      {"score", &TrialRow::score},
      {"opponent_score", &TrialRow::opponent_score},
      {"blocks", &TrialRow::blocks},
      {"static_blocks", &TrialRow::static_blocks},
      {"dynamic_blocks", &TrialRow::dynamic_blocks},
      {"white_faces", &TrialRow::white_faces},
      {"stack_height_mm", &TrialRow::stack_height_mm},
      {"tower_standing", &TrialRow::tower_standing},
      {"last_place_s", &TrialRow::last_place_s},
      {"longest_idle_s", &TrialRow::longest_idle_s},
      {"longest_stall_s", &TrialRow::longest_stall_s},
      {"trailing_stall_s", &TrialRow::trailing_stall_s},
      {"blocks_left_on_platforms", &TrialRow::blocks_left_on_platforms},
      {"picks_attempted", &TrialRow::picks_attempted},
      {"picks_succeeded", &TrialRow::picks_succeeded},
      {"failed_picks", &TrialRow::failed_picks},
      {"drops", &TrialRow::drops},
      {"interceptions_attempted", &TrialRow::interceptions_attempted},
      {"interceptions_closed", &TrialRow::interceptions_closed},
      {"interceptions_succeeded", &TrialRow::interceptions_succeeded},
      {"collisions", &TrialRow::collisions},
      {"safe_holds", &TrialRow::safe_holds},
      {"planner_solves", &TrialRow::planner_solves},
      {"rate_rad_per_s", &TrialRow::rate_rad_per_s},
      {"radius_m", &TrialRow::radius_m},
      {"phase_rad", &TrialRow::phase_rad},
      {"lifted", &TrialRow::lifted},
      {"time_to_grasp_s", &TrialRow::time_to_grasp_s},
      {"replans", &TrialRow::replans},
      {"omega_estimate_rad_per_s", &TrialRow::omega_estimate_rad_per_s},
      {"omega_std_rad_per_s", &TrialRow::omega_std_rad_per_s},
      // Timings last: they differ from run to run, nothing before them does.
      {"planner_ms_median", &TrialRow::planner_ms_median},
      {"planner_ms_max", &TrialRow::planner_ms_max},
  };
  return columns;
}

const char* const kFixed[] = {"index", "seed", "test", "policy", "opponent", "sensing", "status"};

// Doubles with 17 significant digits: they read back to the same bits, so a
// merged batch is identical to one run whole.
std::string Number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string Quoted(const std::string& text) {
  std::string q = "\"";
  for (const char c : text) {
    if (c == '"')
      q += "\"\"";
    else
      q += (c == '\n' || c == '\r') ? ' ' : c;
  }
  return q + "\"";
}

// Splits one CSV line (fields may be quoted, "" inside quotes is a quote).
bool SplitCsv(const std::string& line, std::vector<std::string>* fields) {
  fields->assign(1, "");
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields->back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields->back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields->emplace_back();
    } else {
      fields->back() += c;
    }
  }
  return !quoted;
}

bool ParseDouble(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(*v);
}

bool ParseInt(const std::string& s, long long lo, long long hi, long long* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtoll(s.c_str(), &end, 10);
  return errno == 0 && end == s.c_str() + s.size() && *v >= lo && *v <= hi;
}

}  // namespace

const char* ToString(TrialStatus status) {
  switch (status) {
    case TrialStatus::kOk:
      return "ok";
    case TrialStatus::kTimeout:
      return "timeout";
    case TrialStatus::kCrashed:
      return "crashed";
    case TrialStatus::kFailed:
      return "failed";
  }
  return "?";
}

bool ParseTrialStatus(const std::string& text, TrialStatus* status) {
  for (const TrialStatus s :
       {TrialStatus::kOk, TrialStatus::kTimeout, TrialStatus::kCrashed, TrialStatus::kFailed}) {
    if (text == ToString(s)) {
      *status = s;
      return true;
    }
  }
  return false;
}

const std::vector<std::string> kTrialColumns = [] {
  std::vector<std::string> names(std::begin(kFixed), std::end(kFixed));
  for (const Column& c : OptionalColumns()) names.push_back(c.name);
  names.push_back("wall_time_s");
  names.push_back("message");
  return names;
}();

std::string CsvHeader() {
  std::string h;
  for (const std::string& name : kTrialColumns) h += (h.empty() ? "" : ",") + name;
  return h;
}

std::string ToCsv(const TrialRow& row) {
  std::string s = std::to_string(row.index) + "," + std::to_string(row.seed) + "," + row.test +
                  "," + row.policy + "," + row.opponent + "," + row.sensing + "," +
                  ToString(row.status);
  for (const Column& c : OptionalColumns()) {
    s += ",";
    if (const auto* m = std::get_if<OptInt>(&c.member)) {
      if (row.*(*m)) s += std::to_string(*(row.*(*m)));
    } else if (const auto* d = std::get_if<OptDouble>(&c.member)) {
      if (row.*(*d)) s += Number(*(row.*(*d)));
    } else if (const auto* b = std::get_if<OptBool>(&c.member)) {
      if (row.*(*b)) s += *(row.*(*b)) ? "1" : "0";
    }
  }
  return s + "," + Number(row.wall_time_s) + "," + Quoted(row.message);
}

bool FromCsv(const std::string& line, TrialRow* row, std::string* why) {
  std::vector<std::string> f;
  if (!SplitCsv(line, &f)) {
    *why = "an unclosed quote";
    return false;
  }
  if (f.size() != kTrialColumns.size()) {
    *why = std::to_string(f.size()) + " fields, expected " + std::to_string(kTrialColumns.size());
    return false;
  }
  TrialRow r;
  long long i = 0;
  if (!ParseInt(f[0], 0, 1000000, &i)) {
    *why = "index: not an integer in [0, 1000000]: '" + f[0] + "'";
    return false;
  }
  r.index = int(i);
  char* end = nullptr;
  errno = 0;
  r.seed = std::strtoull(f[1].c_str(), &end, 10);
  if (f[1].empty() || f[1][0] == '-' || errno != 0 || end != f[1].c_str() + f[1].size()) {
    *why = "seed: not an unsigned integer: '" + f[1] + "'";
    return false;
  }
  // The names come from closed sets, written unquoted: anything else (a
  // comma or a quote in them, found by fuzzing) is not a row lynxstack wrote.
  TrialTest test;
  control::PolicyKind policy;
  SensingPreset sensing;
  if (!ParseTrialTest(f[2], &test)) {
    *why = "test: not static, dynamic, untimed, match or intercept: '" + f[2] + "'";
    return false;
  }
  for (const std::size_t k : {std::size_t(3), std::size_t(4)}) {
    // A script is named "script:PATH", its path without commas or quotes.
    const bool script = f[k].rfind("script:", 0) == 0 && f[k].size() > 7 &&
                        f[k].find_first_of(",\"\r\n") == std::string::npos;
    if (!script && !control::ParsePolicyKind(f[k], &policy)) {
      *why = std::string(k == 3 ? "policy" : "opponent") + ": not a policy: '" + f[k] + "'";
      return false;
    }
  }
  if (!ParseSensingPreset(f[5], &sensing)) {
    *why = "sensing: not camera or exact: '" + f[5] + "'";
    return false;
  }
  r.test = f[2];
  r.policy = f[3];
  r.opponent = f[4];
  r.sensing = f[5];
  if (!ParseTrialStatus(f[6], &r.status)) {
    *why = "status: not ok, timeout, crashed or failed: '" + f[6] + "'";
    return false;
  }
  std::size_t k = 7;
  for (const Column& c : OptionalColumns()) {
    const std::string& v = f[k++];
    if (v.empty()) continue;
    if (const auto* m = std::get_if<OptInt>(&c.member)) {
      long long x = 0;
      if (!ParseInt(v, -1000000000, 1000000000, &x)) {
        *why = std::string(c.name) + ": not an integer: '" + v + "'";
        return false;
      }
      r.*(*m) = int(x);
    } else if (const auto* d = std::get_if<OptDouble>(&c.member)) {
      double x = 0;
      if (!ParseDouble(v, &x)) {
        *why = std::string(c.name) + ": not a finite number: '" + v + "'";
        return false;
      }
      r.*(*d) = x;
    } else if (const auto* b = std::get_if<OptBool>(&c.member)) {
      if (v != "0" && v != "1") {
        *why = std::string(c.name) + ": not 0 or 1: '" + v + "'";
        return false;
      }
      r.*(*b) = v == "1";
    }
  }
  if (!ParseDouble(f[k], &r.wall_time_s) || r.wall_time_s < 0) {
    *why = "wall_time_s: not a number >= 0: '" + f[k] + "'";
    return false;
  }
  r.message = f[k + 1];
  *row = r;
  return true;
}

bool ReadTrialsCsv(const std::string& path, std::vector<TrialRow>* rows, std::string* why) {
  std::ifstream in(path);
  if (!in) {
    *why = path + ": cannot be read";
    return false;
  }
  return ReadTrialsCsv(in, path, rows, why);
}

bool ReadTrialsCsv(std::istream& in, const std::string& path, std::vector<TrialRow>* rows,
                   std::string* why) {
  std::string line;
  int n = 0;
  rows->clear();
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != CsvHeader()) {
        *why = path + ":1: not the trials header (lynxstack trials writes: " + CsvHeader() + ")";
        return false;
      }
      continue;
    }
    if (line.empty()) continue;
    TrialRow r;
    std::string what;
    if (!FromCsv(line, &r, &what)) {
      *why = path + ":" + std::to_string(n) + ": " + what;
      return false;
    }
    rows->push_back(r);
  }
  if (n == 0) {
    *why = path + ": empty (no header)";
    return false;
  }
  return true;
}

void WriteTrialsCsv(const std::string& path, const std::vector<TrialRow>& rows) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot be written");
  out << CsvHeader() << "\n";
  for (const TrialRow& r : rows) out << ToCsv(r) << "\n";
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace lynxstack::trials
