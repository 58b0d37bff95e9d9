// Helpers shared by the test programs.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "sappo/coverage/coverage.hpp"
#include "sappo/geometry/io.hpp"

namespace sappo::test {

using geometry::Beacon;
using geometry::FloorPlan;
using geometry::Vec2;

std::string read_file(const std::string& path);
std::string data_path(const std::string& name);     // tests/data/<name>
std::string example_path(const std::string& name);  // examples/<name>

// Parse through the real loaders; a failure is a test failure (thrown as std::runtime_error).
FloorPlan plan_from_json(const nlohmann::json& doc, const std::string& name = "test.json");
FloorPlan plan_from_text(const std::string& text, const std::string& name = "test.json");
std::vector<Beacon> beacons_from_json(const nlohmann::json& beacons_array, const FloorPlan& plan);
FloorPlan example_house();
std::vector<Beacon> example_beacons(const FloorPlan& house);

// A rigid motion, optionally with a mirror (x ↦ −x first): applied to every coordinate of a
// plan and its beacons, yaw included. Results go back through the loaders, so orientation
// normalisation and validation run on them too.
struct Motion {
  double angle_deg = 0.0;
  bool mirror = false;
  Vec2 shift{0.0, 0.0};
  Vec2 apply(Vec2 p) const;
  double apply_yaw_deg(double yaw) const;
};
inline void PrintTo(const Motion& m, std::ostream* os) {
  *os << "rotate " << m.angle_deg << " deg" << (m.mirror ? ", mirrored" : "") << ", shift (" << m.shift.x << ", "
      << m.shift.y << ")";
}
FloorPlan moved(const FloorPlan& plan, const Motion& m);
std::vector<Beacon> moved(const std::vector<Beacon>& beacons, const Motion& m, const FloorPlan& moved_plan);

// A golden record: its name (for test names and messages) and its JSON.
struct Record {
  std::string name;
  nlohmann::json data;
};
inline void PrintTo(const Record& r, std::ostream* os) { *os << r.name; }
// Records of tests/data/<file> under `key`; throws when there are none (an empty corpus
// must fail loudly, not pass quietly).
std::vector<Record> load_records(const std::string& file, const std::string& key);
inline std::string record_name(const ::testing::TestParamInfo<Record>& info) { return info.param.name; }

// Runs the built `sappo` binary with arguments; captures exit code, stdout and stderr.
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};
RunResult run_sappo(const std::vector<std::string>& args);

// A fresh empty directory under the system temp dir.
std::string temp_dir(const std::string& tag);
void write_file(const std::string& path, const std::string& text);

}  // namespace sappo::test
