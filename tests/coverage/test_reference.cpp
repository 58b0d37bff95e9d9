// SPEC §12: the seed's reference numbers, one test per golden record in tests/data/reference.json.
#include <gtest/gtest.h>

#include <cmath>

#include "support.hpp"

namespace sappo::test {
namespace {

using nlohmann::json;

std::vector<Record> load_cases() { return load_records("reference.json", "cases"); }

double quantity(const coverage::RoomCoverage& r, const std::string& q) {
  if (q == "covered_1") return r.covered_m2[0];
  if (q == "covered_2") return r.covered_m2[1];
  if (q == "covered_3") return r.covered_m2[2];
  if (q == "area") return r.area_m2;
  if (q == "navigable") return r.navigable_m2;
  if (q == "localizable_fraction") return r.localizable_fraction;
  if (q == "ambiguous") return r.ambiguous_m2;
  throw std::runtime_error("unknown quantity " + q);
}

class Reference : public ::testing::TestWithParam<Record> {};

TEST_P(Reference, ReproducesTheSeed) {
  const json& c = GetParam().data;
  SCOPED_TRACE(c.at("source").get<std::string>());
  const FloorPlan plan = plan_from_json(c.at("floorplan"));
  const auto beacons = beacons_from_json(c.at("beacons"), plan);
  const coverage::Scene scene(plan);
  const auto report = coverage::evaluate(scene, beacons);
  for (const auto& e : c.at("expect")) {
    const std::string room = e.at("room");
    const auto it = std::find_if(report.rooms.begin(), report.rooms.end(), [&](const auto& r) { return r.id == room; });
    ASSERT_NE(it, report.rooms.end()) << room;
    const double expected = e.at("value");
    const double got = quantity(*it, e.at("quantity"));
    const double rel = std::abs(got - expected) / std::abs(expected);
    EXPECT_LE(rel, e.at("rel_tol").get<double>())
        << e.at("quantity").get<std::string>() << ": got " << got << ", expected " << expected;
  }
}

INSTANTIATE_TEST_SUITE_P(Spec12, Reference, ::testing::ValuesIn(load_cases()), record_name);

TEST(Reference, CorpusIsNotEmpty) { EXPECT_GE(load_cases().size(), 5u); }

// SPEC §12: 25 µs of jitter at 20 °C (c = 343.2 m/s) is 8.6 mm of range (seed §13: 8.5 mm).
TEST(Reference, JitterToRange) {
  geometry::SystemParams s;
  EXPECT_NEAR(coverage::speed_of_sound(20.0), 343.2, 0.05);
  EXPECT_NEAR(coverage::range_sigma_m(s), 0.0086, 0.00005);
}

}  // namespace
}  // namespace sappo::test
