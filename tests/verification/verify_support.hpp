// The fixture of the simulate-and-verify tests (test_verify*.cpp): the example house's plan in a
// folder of its own, and simulate-then-verify through the real binary.
#pragma once

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "plans.hpp"
#include "sappo/geometry/plan_file.hpp"
#include "support.hpp"

namespace sappo::test {

using nlohmann::json;

class Verify : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(temp_dir("verify"));
    write_file(plan(), geometry::plan_to_json(example_plan()));
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::string plan() { return *dir_ + "/plan.json"; }
  static std::string path(const std::string& name) { return *dir_ + "/" + name; }

  // simulate into NAME.csv (and NAME.truth.csv), then verify with the truth; the JSON report.
  static json simulate_and_verify(const std::string& name, const std::vector<std::string>& simulate_flags,
                                  const std::vector<std::string>& verify_flags = {}) {
    std::vector<std::string> sim = {"simulate", plan(), "-o", path(name + ".csv"), "--quiet"};
    sim.insert(sim.end(), simulate_flags.begin(), simulate_flags.end());
    const auto s = run_sappo(sim);
    EXPECT_EQ(s.exit_code, 0) << s.err;
    return verify(name, verify_flags);
  }
  static json verify(const std::string& name, const std::vector<std::string>& verify_flags = {}) {
    std::vector<std::string> ver = {
        "verify",           plan(), "--log", path(name + ".csv"), "--truth", path(name + ".truth.csv"), "--json", "-o",
        path(name + "-out")};
    ver.insert(ver.end(), verify_flags.begin(), verify_flags.end());
    std::filesystem::create_directories(path(name + "-out"));
    const auto v = run_sappo(ver);
    EXPECT_EQ(v.exit_code, 0) << v.err;
    return v.exit_code == 0 ? json::parse(v.out) : json::object();
  }

  inline static std::string* dir_ = nullptr;
};

double ratio(const json& stats) { return stats["rmse_m"].get<double>() / stats["crlb_rmse_m"].get<double>(); }

}  // namespace sappo::test
