// The pieces that let `sappo verify` stream (issue 22), each against a plain computation this
// test makes itself: the bounded percentiles against sorting, the file reader (a megabyte at a
// time) against the same text parsed whole, the truth cursor against path_at().
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sappo/coverage/coverage.hpp"
#include "sappo/verification/logs.hpp"
#include "sappo/verification/verify.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

namespace vf = verification;

double nearest_rank(std::vector<double> v, double p) { return coverage::percentile(v, p); }

// Errors of many shapes (a normal's magnitude, a long tail, repeated values, zeros): every
// percentile is a value of the data, never below the exact nearest rank and at most 1/4096
// of it above; sums, shares and the maximum are exact.
TEST(StreamingStats, BinnedPercentilesAreWithinOnePartIn4096OfTheExactOnes) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 0.008);
  std::exponential_distribution<double> tail(20.0);
  for (int shape = 0; shape < 4; ++shape) {
    std::vector<double> values;
    vf::ErrorAccumulator acc;
    double sum = 0.0;
    std::size_t in1 = 0, gross = 0;
    for (int i = 0; i < 200000; ++i) {
      double e = 0.0;
      switch (shape) {
        case 0:
          e = std::abs(normal(rng));
          break;
        case 1:
          e = tail(rng);
          break;
        case 2:
          e = 0.001 * static_cast<double>(rng() % 7);
          break;  // few values, zeros among them
        default:
          e = i % 3 == 0 ? 0.0 : std::abs(normal(rng)) * 1e-6;
          break;
      }
      values.push_back(e);
      acc.add(e, 0.0);
      sum += e;
      in1 += e <= 0.01;
      gross += e > 0.25;
    }
    const auto s = acc.stats();
    EXPECT_EQ(s.fixes, values.size());
    EXPECT_NEAR(s.mean, sum / static_cast<double>(values.size()), 1e-15);
    EXPECT_EQ(s.max, *std::max_element(values.begin(), values.end()));
    EXPECT_DOUBLE_EQ(s.within_1cm, static_cast<double>(in1) / static_cast<double>(values.size()));
    EXPECT_EQ(s.gross, gross) << "shape " << shape;
    if (shape == 1) {
      EXPECT_GT(gross, 500u);  // the long tail has some
    }
    std::vector<double> sorted = values;
    std::sort(sorted.begin(), sorted.end());
    for (const double p : {1.0, 50.0, 90.0, 99.0, 99.9, 100.0}) {
      const double exact = nearest_rank(values, p);
      const double got = acc.percentile(p);
      EXPECT_GE(got, exact) << "shape " << shape << " p" << p;
      EXPECT_LE(got, exact * (1.0 + 1.0 / 4096.0)) << "shape " << shape << " p" << p;
      EXPECT_TRUE(std::binary_search(sorted.begin(), sorted.end(), got)) << "not a value of the data: " << got;
      if (shape == 2) {
        EXPECT_EQ(got, exact) << "few distinct values: exact";
      }
    }
  }
  vf::ErrorAccumulator empty;
  EXPECT_TRUE(std::isnan(empty.percentile(50.0)));
  EXPECT_EQ(empty.stats().fixes, 0u);
}

// verify's gross errors (issue 34), in its JSON and its text: the count of usable fixes more
// than 0.25 m off, and the worst; null and no worst when there is none.
TEST(StreamingStats, GrossErrorsAreCountedInTheJsonAndTheText) {
  for (const bool any : {true, false}) {
    vf::ErrorAccumulator all, localizable;
    for (const double e : {0.004, 0.012, 0.251, 1.87, 0.249}) {
      if (!any && e > 0.25) continue;
      all.add(e, 0.0);
      if (e != 1.87) localizable.add(e, 0.0);
    }
    vf::Verification v;
    v.cycles = 5;
    v.fixes = all.count();
    v.all = all.stats();
    v.localizable = localizable.stats();
    v.settled = localizable.stats();
    const auto j = nlohmann::json::parse(vf::verification_json(v));
    EXPECT_EQ(j["gross_errors"].get<int>(), any ? 2 : 0);
    EXPECT_EQ(j["gross_error_m"]["over"].get<double>(), 0.25);
    EXPECT_EQ(j["localizable"]["gross_errors"].get<int>(), any ? 1 : 0);
    const std::string text = vf::verification_text(v, "none");
    if (any) {
      EXPECT_DOUBLE_EQ(j["gross_error_m"]["worst"].get<double>(), 1.87);
      EXPECT_NE(
          text.find("Gross errors (usable fixes more than 0.25 m off): 2, the worst 1.87 m; 1 of them where the plan "
                    "localizes."),
          std::string::npos)
          << text;
    } else {
      EXPECT_TRUE(j["gross_error_m"]["worst"].is_null());
      EXPECT_NE(text.find("Gross errors (usable fixes more than 0.25 m off): 0.\n"), std::string::npos) << text;
    }
  }
}

// A log of lines long and short, CRLF and LF, with a BOM and without a last newline, read from a
// file in megabyte chunks (lines straddle the chunk borders), gives the rows the same text
// parsed whole does; a bad row far into it is named by its line either way.
TEST(StreamingReader, AFileReadInChunksGivesTheRowsOfTheWholeText) {
  geometry::PlanFile plan;
  plan.floorplan = example_house();
  plan.beacons = example_beacons(plan.floorplan);
  std::string text = "\xEF\xBB\xBF" + std::string(vf::kLogHeader) + "\r\n";
  std::mt19937_64 rng(3);
  // Over 2 MB: rows of varying length (robot names up to 141 bytes) cross both chunk borders.
  long long cycle = 0;
  double t = 0.0;
  while (text.size() < (5u << 19)) {
    const std::string robot = "R" + std::string(20 * (rng() % 8), 'x');  // 8 robots, at most the limit's 64
    for (int k = 0; k < 3; ++k) {
      text += std::to_string(cycle) + "," + std::to_string(t) + "," + robot + "," +
              plan.beacons[rng() % plan.beacons.size()].id + "," + std::to_string(1000 + rng() % 9000) + ".5,20.25" +
              (rng() % 2 ? "\r\n" : "\n");
    }
    ++cycle;
    t += 0.03;
  }
  text.pop_back();  // the last row without its newline
  if (text.back() == '\r') text.pop_back();
  const std::string dir = temp_dir("stream-reader");
  write_file(dir + "/log.csv", text);
  const auto whole = vf::parse_log(text, dir + "/log.csv", plan);
  ASSERT_TRUE(whole.ok()) << whole.error->str();
  const auto read = vf::load_log(dir + "/log.csv", plan);
  ASSERT_TRUE(read.ok()) << read.error->str();
  ASSERT_EQ(read.value->size(), whole.value->size());
  ASSERT_GT(read.value->size(), 10000u);
  for (std::size_t i = 0; i < read.value->size(); ++i) {
    const auto& a = (*read.value)[i];
    const auto& b = (*whole.value)[i];
    ASSERT_TRUE(a.cycle == b.cycle && a.t_s == b.t_s && a.robot == b.robot && a.beacon == b.beacon &&
                a.tof_us == b.tof_us && a.temperature_c == b.temperature_c)
        << "row " << i;
  }
  // A bad row past the second megabyte.
  std::size_t line = 1;
  for (char c : text) line += c == '\n';
  const std::string bad = text + "\n" + std::to_string(cycle) + ",1e99,R1,B1,1000,20\n";
  write_file(dir + "/bad.csv", bad);
  const auto refused = vf::load_log(dir + "/bad.csv", plan);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error->path, "line " + std::to_string(line + 1)) << refused.error->str();
  EXPECT_EQ(vf::parse_log(bad, dir + "/bad.csv", plan).error->path, refused.error->path);
  // A line without end (no newline in 64 KiB) is refused, not buffered without bound.
  write_file(dir + "/long.csv", std::string(vf::kLogHeader) + "\n" + std::string(200000, '1'));
  const auto long_line = vf::load_log(dir + "/long.csv", plan);
  ASSERT_FALSE(long_line.ok());
  EXPECT_NE(long_line.error->message.find("longer than 65536 bytes"), std::string::npos) << long_line.error->str();
}

// The cursor, asked at times that never decrease (some before the first row, some after the
// last, several at one row's time), interpolates as path_at() over the whole path does.
TEST(StreamingReader, TheTruthCursorInterpolatesAsPathAt) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<vf::PathPoint> path;
  double t = 5.0;
  for (int i = 0; i < 3000; ++i) {
    path.push_back({t, 10.0 * u(rng), 10.0 * u(rng), 720.0 * u(rng) - 360.0});
    t += 0.001 + 0.1 * u(rng);
  }
  const std::string dir = temp_dir("stream-truth");
  write_file(dir + "/truth.csv", vf::path_to_csv(path));
  const auto loaded = vf::load_path(dir + "/truth.csv");
  ASSERT_TRUE(loaded.ok());
  auto reader = vf::PathReader::open(dir + "/truth.csv", vf::PathReader::Kind::truth);
  ASSERT_TRUE(reader.ok());
  vf::TruthCursor cursor(std::move(*reader.value));
  double at = 0.0;
  for (int k = 0; k < 20000; ++k) {
    if (k % 50 == 0) {
      // Exactly at a row now and then: the next one's time.
      const auto row = std::lower_bound(loaded.value->begin(), loaded.value->end(), at,
                                        [](const vf::PathPoint& p, double time) { return p.t_s < time; });
      if (row != loaded.value->end()) at = row->t_s;
    }
    vf::PathPoint got;
    ASSERT_TRUE(cursor.at(at, &got));
    const auto want = vf::path_at(*loaded.value, at);
    ASSERT_NEAR(got.x, want.x, 1e-12) << "t " << at;
    ASSERT_NEAR(got.y, want.y, 1e-12) << "t " << at;
    at += 0.02 * u(rng);
  }
  EXPECT_EQ(*cursor.first_t(), loaded.value->front().t_s);
  ASSERT_TRUE(cursor.finish());
  EXPECT_EQ(*cursor.last_t(), loaded.value->back().t_s);
  // A truth may span more than a path may (86 400 s): it is a simulation's, burst by burst.
  write_file(dir + "/long.csv", "t_s,x,y,heading_deg\n0,1,1,0\n100000,1,1,0\n");
  EXPECT_FALSE(vf::load_path(dir + "/long.csv").ok());
  auto truth = vf::PathReader::open(dir + "/long.csv", vf::PathReader::Kind::truth);
  ASSERT_TRUE(truth.ok());
  vf::TruthCursor long_cursor(std::move(*truth.value));
  EXPECT_TRUE(long_cursor.finish()) << long_cursor.error()->str();
}

}  // namespace
}  // namespace sappo::test
