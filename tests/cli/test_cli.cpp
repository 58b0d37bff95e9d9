// Every input a user can get wrong: exit code 2, nothing on stdout, a message naming the file,
// the place in it and the rule (records in tests/data/invalid_inputs.json).
#include <gtest/gtest.h>

#include <filesystem>

#include "support.hpp"

namespace sappo::test {
namespace {

using nlohmann::json;

const json& corpus() {
  static const json doc = json::parse(read_file(data_path("invalid_inputs.json")));
  return doc;
}

std::string substitute(std::string s, const std::string& dir) {
  const std::string key = "{dir}";
  for (auto at = s.find(key); at != std::string::npos; at = s.find(key)) s.replace(at, key.size(), dir);
  return s;
}

// Writes the record's floor plan and beacons (or the valid base ones) into dir.
void write_inputs(const json& c, const std::string& dir) {
  const json& base = corpus().at("base");
  write_file(dir + "/plan.json", c.contains("floorplan_text") ? c.at("floorplan_text").get<std::string>()
                                                              : c.value("floorplan", base.at("floorplan")).dump(2));
  write_file(dir + "/beacons.json", c.contains("beacons_text") ? c.at("beacons_text").get<std::string>()
                                                               : c.value("beacons", base.at("beacons")).dump(2));
}

class BadInput : public ::testing::TestWithParam<Record> {};

TEST_P(BadInput, ExitsWithTwoAndNamesThePlace) {
  const json& c = GetParam().data;
  const std::string dir = temp_dir("cli");
  write_inputs(c, dir);
  const std::string plan = dir + "/" + c.value("floorplan_path", std::string("plan.json"));
  const RunResult r = run_sappo({"coverage", plan, "--beacons", dir + "/beacons.json"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  const std::string where =
      dir + "/" + c.at("expect_file").get<std::string>() + ": " + c.at("expect_path").get<std::string>() + ": ";
  EXPECT_NE(r.err.find(where), std::string::npos) << "expected '" << where << "' in: " << r.err;
  EXPECT_NE(r.err.find(c.at("expect_message").get<std::string>()), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Rules, BadInput, ::testing::ValuesIn(load_records("invalid_inputs.json", "cases")),
                         record_name);

class BadUsage : public ::testing::TestWithParam<Record> {};

TEST_P(BadUsage, ExitsWithTwo) {
  const json& c = GetParam().data;
  const std::string dir = temp_dir("usage");
  write_inputs(json::object(), dir);
  std::vector<std::string> args;
  for (const auto& a : c.at("args")) args.push_back(substitute(a.get<std::string>(), dir));
  const RunResult r = run_sappo(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(c.at("expect_message").get<std::string>()), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Flags, BadUsage, ::testing::ValuesIn(load_records("invalid_inputs.json", "usage")),
                         record_name);

TEST(Cli, ValidBaseInputsPass) {
  const std::string dir = temp_dir("ok");
  write_inputs(json::object(), dir);
  const RunResult r = run_sappo({"coverage", dir + "/plan.json", "--beacons", dir + "/beacons.json", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_EQ(report.at("rooms").size(), 2u);
  std::filesystem::remove_all(dir);
}

TEST(Cli, UnknownKeysAreWarningsNotSilence) {
  const std::string dir = temp_dir("warn");
  json plan = corpus().at("base").at("floorplan");
  plan["rooms"][0]["colour"] = "blue";
  write_file(dir + "/plan.json", plan.dump());
  write_file(dir + "/beacons.json", corpus().at("base").at("beacons").dump());
  const RunResult r = run_sappo({"coverage", dir + "/plan.json", "--beacons", dir + "/beacons.json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find(dir + "/plan.json: rooms[0].colour: unknown key"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(Cli, BuiltInHouseIsTheDefault) {
  const RunResult r = run_sappo({"coverage", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(r.out);
  EXPECT_EQ(report.at("name"), "Example house");
  EXPECT_GE(report.at("rooms").size(), 6u);
}

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run_sappo({"--version"}).exit_code, 0);
  const RunResult help = run_sappo({"coverage", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--beacons"), std::string::npos);
}

}  // namespace
}  // namespace sappo::test

namespace sappo::test {
namespace {

// --model overrides the floor plan's hearing model; the report names the one used, and the beam
// hears more of the built-in house than the sector (no blind zones, wider arcs).
TEST(Cli, ModelFlagSelectsTheHearingModelAndTheReportSaysWhich) {
  const RunResult sector = run_sappo({"coverage", "--json"});
  const RunResult beam = run_sappo({"coverage", "--json", "--model", "beam"});
  ASSERT_EQ(sector.exit_code, 0) << sector.err;
  ASSERT_EQ(beam.exit_code, 0) << beam.err;
  const json s = json::parse(sector.out), b = json::parse(beam.out);
  EXPECT_EQ(s.at("hearing_model"), "sector");
  EXPECT_EQ(b.at("hearing_model"), "beam");
  EXPECT_GT(b.at("house").at("covered_m2").at("1").get<double>(), s.at("house").at("covered_m2").at("1").get<double>());
  const RunResult text = run_sappo({"coverage", "--model", "beam"});
  EXPECT_NE(text.out.find("beam model"), std::string::npos) << text.out;
  const RunResult bad = run_sappo({"coverage", "--model", "cone"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--model"), std::string::npos) << bad.err;
  EXPECT_TRUE(bad.out.empty());
}

TEST(Cli, ABadBeamParameterNamesItsField) {
  const std::string dir = temp_dir("beam");
  json plan = corpus().at("base").at("floorplan");
  plan["system"]["beam_floor_db"] = 5.0;
  write_file(dir + "/plan.json", plan.dump());
  write_file(dir + "/beacons.json", corpus().at("base").at("beacons").dump());
  const RunResult r = run_sappo({"coverage", dir + "/plan.json", "--beacons", dir + "/beacons.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("system.beam_floor_db"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace sappo::test
