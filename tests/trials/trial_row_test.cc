// The trials CSV: rows read back bit for bit, and bad rows are named by
// their column.
#include "lynxstack/trials/trial_row.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <string>

namespace lynxstack::trials {
namespace {

TrialRow RandomRow(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  std::uniform_int_distribution<int> i(-100, 1000);
  std::bernoulli_distribution coin(0.5);
  TrialRow r;
  r.index = std::abs(i(rng));
  r.seed = rng();
  r.test = coin(rng) ? "match" : "intercept";
  r.policy = "optimal";
  r.opponent = coin(rng) ? "seed" : "none";
  r.sensing = coin(rng) ? "camera" : "exact";
  r.status = TrialStatus(std::abs(i(rng)) % 4);
  const std::string pieces[] = {"a, b", "\"quoted\"", "line\nbreak", "", "plain"};
  r.message = pieces[std::abs(i(rng)) % 5] + pieces[std::abs(i(rng)) % 5];
  for (auto* f : {&r.score, &r.blocks, &r.failed_picks, &r.replans, &r.planner_solves,
                  &r.blocks_left_on_platforms}) {
    if (coin(rng)) *f = i(rng);
  }
  for (auto* f : {&r.last_place_s, &r.trailing_stall_s, &r.rate_rad_per_s, &r.omega_std_rad_per_s,
                  &r.planner_ms_max}) {
    if (coin(rng)) *f = u(rng) * std::pow(10.0, i(rng) % 20 - 10);
  }
  for (auto* f : {&r.lifted, &r.tower_standing}) {
    if (coin(rng)) *f = coin(rng);
  }
  r.wall_time_s = std::abs(u(rng));
  return r;
}

TEST(TrialRow, ThousandsOfRandomRowsReadBackBitForBit) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < 5000; ++k) {
    const TrialRow a = RandomRow(rng);
    TrialRow b;
    std::string why;
    ASSERT_TRUE(FromCsv(ToCsv(a), &b, &why)) << why << "\n" << ToCsv(a);
    EXPECT_EQ(ToCsv(a), ToCsv(b));
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.score, b.score);
    EXPECT_EQ(a.last_place_s, b.last_place_s);  // exact: 17 digits
    EXPECT_EQ(a.rate_rad_per_s, b.rate_rad_per_s);
    EXPECT_EQ(a.lifted, b.lifted);
    EXPECT_EQ(a.wall_time_s, b.wall_time_s);
    std::string message = a.message;  // line breaks become spaces
    for (char& c : message) c = c == '\n' ? ' ' : c;
    EXPECT_EQ(message, b.message);
  }
}

TEST(TrialRow, BadFieldsAreNamed) {
  TrialRow r;
  r.score = 12;
  r.rate_rad_per_s = 0.5;
  r.lifted = true;
  const std::string good = ToCsv(r);
  const auto with = [&](const std::string& column, const std::string& value) {
    std::size_t pos = 0;
    for (std::size_t c = 0; c < kTrialColumns.size() && kTrialColumns[c] != column; ++c) {
      pos = good.find(',', pos) + 1;
    }
    const std::size_t end = good.find(',', pos);
    return good.substr(0, pos) + value + good.substr(end);
  };
  const std::pair<std::string, std::string> cases[] = {
      {"index", "-1"},
      {"seed", "x"},
      {"status", "fine"},
      {"score", "1.5"},
      {"rate_rad_per_s", "nan"},
      {"lifted", "yes"},
      {"wall_time_s", "-2"},
      // Found by fuzz_trials_csv: a quote in a name wrote back as another row.
      {"test", "\"ma\"\"tch\""},
      {"policy", "\"opt\"\"imal\""},
      // Found by fuzz_trials_csv (CI run 14): a script path with a quote.
      {"policy", "\"script:a\"\"b\""},
      {"opponent", "\"script:a,b\""},
      {"opponent", "nobody"},
      {"sensing", "eyes"}};
  for (const auto& [column, value] : cases) {
    TrialRow out;
    std::string why;
    EXPECT_FALSE(FromCsv(with(column, value), &out, &why)) << column;
    EXPECT_EQ(why.rfind(column, 0), 0u) << column << ": " << why;
  }
  TrialRow out;
  std::string why;
  EXPECT_FALSE(FromCsv(good + ",extra", &out, &why));
  EXPECT_NE(why.find("fields"), std::string::npos) << why;
}

TEST(TrialRow, AFileWithABadRowSaysWhichLine) {
  const std::string path = ::testing::TempDir() + "trials_bad.csv";
  TrialRow r;
  {
    std::ofstream out(path);
    out << CsvHeader() << "\n" << ToCsv(r) << "\n" << ToCsv(r).substr(2) << "\n";
  }
  std::vector<TrialRow> rows;
  std::string why;
  EXPECT_FALSE(ReadTrialsCsv(path, &rows, &why));
  EXPECT_NE(why.find(path + ":3: "), std::string::npos) << why;
  {
    std::ofstream out(path);
    out << "index,seed\n";
  }
  EXPECT_FALSE(ReadTrialsCsv(path, &rows, &why));
  EXPECT_NE(why.find(path + ":1: not the trials header"), std::string::npos) << why;
  WriteTrialsCsv(path, {r, r});
  ASSERT_TRUE(ReadTrialsCsv(path, &rows, &why)) << why;
  EXPECT_EQ(rows.size(), 2u);
}

}  // namespace
}  // namespace lynxstack::trials
