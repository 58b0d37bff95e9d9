// `sappo verify` on logs it did not write: one from another program (exact ranges plus
// Gaussian noise), and the logs, headers and truths it must refuse with their line.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "random.hpp"
#include "sappo/coverage/scene.hpp"
#include "sappo/verification/simulate.hpp"
#include "verify_support.hpp"

namespace sappo::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A log from another program: exact ranges centre to centre plus Gaussian noise, no ring or
// receiver geometry (a plan whose arrays have no size), one burst per station.
TEST_F(Verify, ALogWrittenByAnotherProgramGivesTheExpectedAccuracy) {
  geometry::PlanFile p = example_plan();
  p.floorplan.system.ring_side_m = 0.0;
  p.floorplan.system.beacon_side_m = 0.0;
  const std::string plan_path = path("foreign-plan.json");
  write_file(plan_path, geometry::plan_to_json(p));
  const coverage::Scene scene(p.floorplan);
  const double c = 331.3 * std::sqrt(1.0 + 20.0 / 273.15);  // dry air at 20 °C (SPEC §2)
  const double sigma_us = 25.0;
  PortableRandom rng(42);  // the same noise with every standard library
  std::ostringstream log, truth;
  log << "cycle,t_s,robot,beacon,tof_us,temperature_c\n";
  truth << "t_s,x,y,heading_deg\n";
  int cycle = 0;
  for (double y = 0.35; y < 10.5; y += 0.4) {
    for (double x = 0.35; x < 11.6; x += 0.4) {
      int heard = 0;
      std::ostringstream rows;
      for (const auto& b : p.beacons) {
        if (!scene.hears(b, {x, y})) continue;
        const double dz = b.z - p.floorplan.system.emitter_height_m;
        const double slant = std::sqrt((x - b.x) * (x - b.x) + (y - b.y) * (y - b.y) + dz * dz);
        char row[160];
        std::snprintf(row, sizeof row, "%d,%.3f,robot,%s,%.3f,20\n", cycle, 2.0 * cycle, b.id.c_str(),
                      slant / c * 1e6 + rng.normal(0.0, sigma_us));
        rows << row;
        ++heard;
      }
      if (heard == 0) continue;
      log << rows.str();
      // The truth holds still around each burst (stations 2 s apart: no gating, no filtering).
      truth << 2.0 * cycle - 0.5 << ',' << x << ',' << y << ",0\n"
            << 2.0 * cycle + 0.5 << ',' << x << ',' << y << ",0\n";
      ++cycle;
    }
  }
  write_file(path("foreign.csv"), log.str());
  write_file(path("foreign.truth.csv"), truth.str());
  fs::create_directories(path("foreign-out"));
  const auto r = run_sappo({"verify", plan_path, "--log", path("foreign.csv"), "--truth", path("foreign.truth.csv"),
                            "--json", "-o", path("foreign-out")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& loc = j["localizable"];
  ASSERT_GT(loc["fixes"].get<int>(), 200) << j.dump();
  // The RMSE of about 270 fixes against the bound: its spread is about 1/√(2·270) ≈ 4 %
  // (twelve noise seeds: 0.93-1.05, mean 0.99, sd 0.036), so the band is ±3-4 spreads.
  EXPECT_LE(ratio(loc), 1.1) << loc.dump();
  EXPECT_GE(ratio(loc), 0.85) << loc.dump();
  // σ = 8.6 mm per range and HDOP between 1 and 2.5: a median of about 1 cm.
  EXPECT_LT(loc["error_m"]["p50"].get<double>(), 0.015);
  EXPECT_LT(loc["error_m"]["max"].get<double>(), 0.08);
}

struct BadLog {
  const char* name;
  const char* rows;     // after the header
  const char* message;  // the rule, after "log.csv: line N: "
  int line;
};

void PrintTo(const BadLog& b, std::ostream* os) { *os << b.name; }

class BadLogs : public Verify, public ::testing::WithParamInterface<BadLog> {};

TEST_P(BadLogs, ExitTwoNameTheLineAndWriteNothing) {
  const BadLog& b = GetParam();
  const std::string dir = path(std::string("bad-") + b.name);
  fs::create_directories(dir);
  const std::string log = dir + "/log.csv";
  write_file(log, std::string("cycle,t_s,robot,beacon,tof_us,temperature_c\n") + b.rows);
  const auto r = run_sappo({"verify", plan(), "--log", log, "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(log + ": line " + std::to_string(b.line) + ": " + b.message), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/positions.csv"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Rules, BadLogs,
    ::testing::Values(
        BadLog{"too_few_fields", "1,0.0,R1,L1,5000\n", "expected 6 fields", 2},
        BadLog{"unknown_beacon", "1,0.0,R1,L1,5000,20\n1,0.0,R1,Z9,5000,20\n",
               "beacon: 'Z9' is not a beacon of the plan", 3},
        BadLog{"time_backwards", "1,1.0,R1,L1,5000,20\n2,0.5,R1,L1,5000,20\n", "t_s of robot 'R1' goes backwards", 3},
        BadLog{"not_finite", "1,0.0,R1,L1,nan,20\n", "tof_us: must be finite", 2},
        BadLog{"not_a_number", "1,0.0,R1,L1,5 ms,20\n", "tof_us: '5 ms' is not a number", 2},
        BadLog{"negative_flight", "1,0.0,R1,L1,-3,20\n", "tof_us: must be in [0.001, 1e+06] µs, got -3", 2},
        BadLog{"cold", "1,0.0,R1,L1,5000,-80\n", "temperature_c: must be in [-40, 60]", 2}),
    [](const ::testing::TestParamInfo<BadLog>& p) { return std::string(p.param.name); });

TEST_F(Verify, BadHeaderAndBadTruthAreRefusedWithTheirLine) {
  const std::string dir = path("bad-header");
  fs::create_directories(dir);
  write_file(dir + "/log.csv", "cycle,time,robot,beacon,tof_us,temperature_c\n");
  auto r = run_sappo({"verify", plan(), "--log", dir + "/log.csv", "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/log.csv: line 1: header must be"), std::string::npos) << r.err;
  write_file(dir + "/log.csv", "cycle,t_s,robot,beacon,tof_us,temperature_c\n1,0.0,R1,L1,5000,20\n");
  write_file(dir + "/truth.csv", "t_s,x,y,heading_deg\n0,1,1,0\n0,2,2,0\n");
  r = run_sappo({"verify", plan(), "--log", dir + "/log.csv", "--truth", dir + "/truth.csv", "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/truth.csv: line 3: t_s must increase"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/positions.csv"));
  // A bad path for simulate, too, and a bad flag.
  r = run_sappo({"simulate", plan(), "--path", dir + "/truth.csv", "-o", dir + "/out.csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir + "/truth.csv: line 3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/out.csv"));
  r = run_sappo({"simulate", plan(), "--path", "grid:-1", "-o", dir + "/out.csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir + "/out.csv"));
  r = run_sappo({"verify", plan(), "--log", dir + "/log.csv", "--filter", "lowpass", "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--filter"), std::string::npos) << r.err;
  r = run_sappo({"verify", plan(), "--log", dir + "/log.csv", "--filter", "track", "--track-alpha", "0", "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--track-alpha: must be in (0, 1]"), std::string::npos) << r.err;
  r = run_sappo({"verify", plan(), "--log", dir + "/log.csv", "--filter", "motion", "--motion-q", "-1", "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--motion-q: must be in (0, 100]"), std::string::npos) << r.err;
  r = run_sappo(
      {"verify", plan(), "--log", dir + "/log.csv", "--filter", "motion", "--motion-max-sigma", "2", "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--motion-max-sigma: must be in [0, 1] m"), std::string::npos) << r.err;
  r = run_sappo(
      {"verify", plan(), "--log", dir + "/log.csv", "--filter", "motion", "--motion-late-share", "-0.1", "-o", dir});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--motion-late-share: must be in [0, 0.5]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/positions.csv"));
}

}  // namespace
}  // namespace sappo::test
