// Radio zones (docs/firmware.md §4.1): a house beyond one radio id space (254 beacons) split
// into zones of whole rooms, each on its own channel with its own ids, and every zone's table
// holding every beacon that hears its floor; houses within one id space unchanged.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <random>
#include <regex>
#include <set>

#include "plans.hpp"
#include "sappo/firmware_config/deployment.hpp"
#include "sappo/firmware_config/firmware.hpp"
#include "sappo/firmware_config/radio.hpp"
#include "support.hpp"

namespace sappo::test {
namespace {

using firmware_config::FirmwareOptions;
using firmware_config::generate_firmware;
using firmware_config::radio_zones;
using firmware_config::RadioZone;
using geometry::PlanFile;

std::map<std::string, std::string> files_of(const geometry::Result<firmware_config::FirmwareFiles>& out) {
  if (!out.ok()) return {};
  return {out.value->begin(), out.value->end()};
}

std::string define(const std::string& text, const std::string& name) {
  std::smatch m;
  const std::regex line("#define " + name + " +\\(?(-?[0-9]+)");
  return std::regex_search(text, m, line) ? m[1].str() : std::string();
}

// The 20 × 10 grid of issue 22, 600 beacons, built once.
const PlanFile& grid() {
  static const PlanFile plan = grid_plan(20, 10);
  return plan;
}
const std::vector<RadioZone>& grid_zones() {
  static const std::vector<RadioZone> zones = [] {
    auto z = radio_zones(grid());
    EXPECT_TRUE(z.ok()) << (z.error ? z.error->str() : "");
    return z.ok() ? *z.value : std::vector<RadioZone>{};
  }();
  return zones;
}

TEST(FirmwareZones, ManyBeaconsAreSplitIntoZonesOfWholeRoomsWithinOneIdSpace) {
  const auto& zones = grid_zones();
  ASSERT_EQ(grid().beacons.size(), 600u);
  ASSERT_GE(zones.size(), 3u);  // 600 beacons in 254 ids each, and guests besides
  std::vector<int> home(600, -1), room_zone(200, -1);
  for (std::size_t z = 0; z < zones.size(); ++z) {
    EXPECT_LE(zones[z].members.size(), 254u) << "zone " << z;
    EXPECT_GT(zones[z].home, 0);
    EXPECT_EQ(std::set<int>(zones[z].members.begin(), zones[z].members.end()).size(), zones[z].members.size());
    for (int r : zones[z].rooms) {
      EXPECT_EQ(room_zone[r], -1) << "room " << r << " in two zones";
      room_zone[r] = static_cast<int>(z);
    }
    for (int k = 0; k < static_cast<int>(zones[z].members.size()); ++k) {
      const int b = zones[z].members[static_cast<std::size_t>(k)];
      const int room = grid().floorplan.room_index(grid().beacons[static_cast<std::size_t>(b)].room);
      const bool mounted_here = std::count(zones[z].rooms.begin(), zones[z].rooms.end(), room) > 0;
      EXPECT_EQ(k < zones[z].home, mounted_here) << "zone " << z << " member " << k;
      if (k < zones[z].home) {
        EXPECT_EQ(home[static_cast<std::size_t>(b)], -1) << "beacon " << b << " has two home zones";
        home[static_cast<std::size_t>(b)] = static_cast<int>(z);
      }
    }
  }
  EXPECT_EQ(std::count(home.begin(), home.end(), -1), 0) << "a beacon without a zone";
  EXPECT_EQ(std::count(room_zone.begin(), room_zone.end(), -1), 0) << "a room without a zone";
  // Zones that an open door joins are on different channels, and inside the ISM band.
  for (const auto& o : grid().floorplan.openings) {
    const int a = room_zone[static_cast<std::size_t>(grid().floorplan.room_index(o.rooms[0]))];
    const int b = room_zone[static_cast<std::size_t>(grid().floorplan.room_index(o.rooms[1]))];
    if (a != b) {
      EXPECT_NE(zones[static_cast<std::size_t>(a)].channel, zones[static_cast<std::size_t>(b)].channel);
    }
  }
  for (const auto& z : zones) {
    EXPECT_GE(z.channel, 74);
    EXPECT_LE(z.channel, 83);
  }
}

// At random points of the floor, every beacon of the house that hears the robot (each zone's
// home beacons, through the core's own hearing) is in the table of the zone of the point's
// room: the robot listening to that zone misses none.
TEST(FirmwareZones, AZonesTableHoldsEveryBeaconThatHearsItsFloor) {
  const auto& zones = grid_zones();
  ASSERT_FALSE(zones.empty());
  std::vector<std::unique_ptr<firmware_config::HostDeployment>> tables;
  ASSERT_FALSE(firmware_config::build_zone_deployments(grid(), FirmwareOptions(), &tables));
  ASSERT_EQ(tables.size(), zones.size());
  // One zone alone, as the robot's load_zone() fills it: member k is radio id k + 1.
  auto last = std::make_unique<firmware_config::HostDeployment>();
  const int z_last = static_cast<int>(zones.size()) - 1;
  ASSERT_FALSE(firmware_config::build_zone_deployment(grid(), FirmwareOptions(), z_last, last.get()));
  ASSERT_EQ(last->beacon_count(), static_cast<int>(zones.back().members.size()));
  EXPECT_EQ(last->index_of_id(static_cast<std::uint8_t>(zones.back().home + 1)), zones.back().home);
  EXPECT_TRUE(firmware_config::build_zone_deployment(grid(), FirmwareOptions(), z_last + 1, last.get()).has_value());
  std::vector<int> room_zone(200);
  for (std::size_t z = 0; z < zones.size(); ++z) {
    for (int r : zones[z].rooms) room_zone[static_cast<std::size_t>(r)] = static_cast<int>(z);
  }
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> x(0.05, 59.95), y(0.05, 29.95);
  int heard = 0, guests_heard = 0;
  for (int i = 0; i < 2000; ++i) {
    const core::Vec2<double> p{x(rng), y(rng)};
    const int room = tables[0]->room_at(p);
    ASSERT_GE(room, 0);
    const RadioZone& zone = zones[static_cast<std::size_t>(room_zone[static_cast<std::size_t>(room)])];
    const std::set<int> members(zone.members.begin(), zone.members.end());
    for (std::size_t z = 0; z < zones.size(); ++z) {
      for (int k = 0; k < zones[z].home; ++k) {
        if (!tables[z]->hears(k, p)) continue;
        ++heard;
        const int b = zones[z].members[static_cast<std::size_t>(k)];
        EXPECT_EQ(members.count(b), 1u) << "beacon " << grid().beacons[static_cast<std::size_t>(b)].id << " hears ("
                                        << p.x << ", " << p.y << ") but is not in its zone's table";
        guests_heard += &zones[z] != &zone;
      }
    }
  }
  EXPECT_GT(heard, 2000 * 2);
  EXPECT_GT(guests_heard, 0) << "no point near a border heard from the next zone";
}

TEST(FirmwareZones, EveryBeaconHeaderCarriesAUniqueZoneAndIdAndItsReports) {
  const auto out = generate_firmware(grid());
  ASSERT_TRUE(out.ok()) << out.error->str();
  const auto files = files_of(out);
  const auto& zones = grid_zones();
  std::set<std::pair<int, int>> seen;
  int beacons = 0;
  for (const auto& [name, text] : files) {
    if (name.rfind("beacon_", 0) != 0) continue;
    ++beacons;
    const int zone = std::stoi(define(text, "SAPPO_BEACON_ZONE"));
    const int id = std::stoi(define(text, "SAPPO_BEACON_ID"));
    EXPECT_GE(id, 1);
    EXPECT_LE(id, 254);
    EXPECT_TRUE(seen.insert({zone, id}).second) << name << ": zone " << zone << " id " << id << " twice";
    ASSERT_LT(zone, static_cast<int>(zones.size()));
    EXPECT_EQ(std::stoi(define(text, "SAPPO_NRF_CHANNEL")), zones[static_cast<std::size_t>(zone)].channel);
    // Its home report first, then one per zone it is a guest of, each {channel, id there}.
    const std::string b = name.substr(7, name.size() - 9);
    int index = -1;
    for (std::size_t i = 0; i < grid().beacons.size(); ++i) {
      if (grid().beacons[i].id == b) index = static_cast<int>(i);
    }
    ASSERT_GE(index, 0) << name;
    std::string expected =
        "{" + std::to_string(zones[static_cast<std::size_t>(zone)].channel) + "U, " + std::to_string(id) + "U}";
    int reports = 1;
    for (std::size_t z = 0; z < zones.size(); ++z) {
      const auto& m = zones[z].members;
      const auto at = std::find(m.begin() + zones[z].home, m.end(), index);
      if (at == m.end()) continue;
      ++reports;
      expected += ", {" + std::to_string(zones[z].channel) + "U, " + std::to_string(at - m.begin() + 1) + "U}";
    }
    EXPECT_EQ(std::stoi(define(text, "SAPPO_BEACON_REPORTS")), reports) << name;
    std::string table = text.substr(text.find("sappo_reports[SAPPO_BEACON_REPORTS][2]"));
    table = table.substr(table.find('{') + 1, table.find(";") - table.find('{') - 2);
    table = std::regex_replace(table, std::regex(R"( /\* zone \d+ \*/|\n +)"), "");
    table = std::regex_replace(table, std::regex(R"(,(?=\{))"), ", ");
    EXPECT_EQ(table, expected) << name;
  }
  EXPECT_EQ(beacons, 600);
  const std::string& robot = files.at("sappo_deployment.h");
  EXPECT_EQ(define(robot, "SAPPO_ZONES"), std::to_string(zones.size()));
  std::size_t largest = 0, members = 0;
  for (const auto& z : zones) largest = std::max(largest, z.members.size()), members += z.members.size();
  EXPECT_EQ(define(robot, "SAPPO_ZONE_MAX_BEACONS"), std::to_string(largest));
  EXPECT_EQ(define(robot, "SAPPO_ZONE_MEMBERS"), std::to_string(members));
  EXPECT_EQ(define(robot, "SAPPO_DEPLOYMENT_BEACONS"), "600");
  // Deterministic: the same plan, the same zones and bytes.
  EXPECT_EQ(*generate_firmware(grid()).value, *out.value);
}

// A house within one id space is one zone: no zone macros, and the bytes of before zones
// (FNV-1a of each file, taken from the generator before radio zones existed; the robot
// header's since it carries the hearing model, SAPPO_HEARING_MODEL and each beacon's R0).
TEST(FirmwareZones, AHouseOfOneZoneIsWrittenAsBeforeZones) {
  const auto out = generate_firmware(example_plan());
  ASSERT_TRUE(out.ok());
  const auto files = files_of(out);
  EXPECT_EQ(files.at("sappo_deployment.h").find("ZONE"), std::string::npos);
  EXPECT_EQ(files.at("beacon_L1.h").find("ZONE"), std::string::npos);
  std::string fingerprint;
  for (const auto& [name, text] : files) {
    if (name.rfind("sappo/core/", 0) == 0) continue;
    char hash[20];
    std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(firmware_config::fnv1a64(text)));
    fingerprint += name + " " + hash + "\n";
  }
  EXPECT_EQ(fingerprint, read_file(data_path("firmware_one_zone_fnv.txt")));
  auto z = radio_zones(example_plan());
  ASSERT_TRUE(z.ok());
  ASSERT_EQ(z.value->size(), 1u);
  EXPECT_EQ(z.value->front().members.size(), 13u);
}

TEST(FirmwareZones, TheZoneCapIsAnOption) {
  FirmwareOptions options;
  options.zone_max_beacons = 10;
  const auto z = radio_zones(example_plan(), options);
  ASSERT_TRUE(z.ok()) << z.error->str();
  EXPECT_GE(z.value->size(), 2u);
  for (const auto& zone : *z.value) EXPECT_LE(zone.members.size(), 10u);
  EXPECT_TRUE(generate_firmware(example_plan(), options).ok());
  options.zone_max_beacons = 1;
  geometry::FieldError why;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_EQ(why.field, "zone_max_beacons");
  // A room is never split: more beacons in one room than a zone has ids is refused.
  const auto crowded = generate_firmware(crowded_plan(255));
  ASSERT_FALSE(crowded.ok());
  EXPECT_EQ(crowded.error->path, "beacons[254]");
  EXPECT_NE(crowded.error->message.find("never split"), std::string::npos) << crowded.error->message;
}

}  // namespace
}  // namespace sappo::test
