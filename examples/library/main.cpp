// Calling the coverage engine from your own code.
//
//   coverage_example                      the seed's test room, built in code
//   coverage_example PLAN.json BEACONS.json
#include <iostream>

#include <sappo/coverage/coverage.hpp>
#include <sappo/geometry/io.hpp>

int main(int argc, char** argv) {
  using namespace sappo;
  geometry::FloorPlan plan;
  std::vector<geometry::Beacon> beacons;
  if (argc == 3) {
    // Files go through the same validation as the CLI; errors name file, JSON path and rule.
    auto loaded_plan = geometry::load_floorplan(argv[1]);
    if (!loaded_plan.ok()) {
      std::cerr << loaded_plan.error->str() << "\n";
      return 2;
    }
    plan = *loaded_plan.value;
    auto loaded_beacons = geometry::load_beacons(argv[2], plan);
    if (!loaded_beacons.ok()) {
      std::cerr << loaded_beacons.error->str() << "\n";
      return 2;
    }
    beacons = *loaded_beacons.value;
  } else {
    // The seed's test room (§6.2) in its simplified mode: beacon and emitter at one height.
    plan.name = "Seed test room";
    plan.rooms.push_back({"living", "Living room", {{0, 0}, {10, 0}, {10, 4.5}, {0, 4.5}}, {}, {}});
    plan.system.emitter_height_m = plan.system.beacon_height_m;
    plan.system.robot_radius_m = 0.0;
    geometry::Beacon b1;
    b1.id = "B1";
    b1.room = "living";
    b1.yaw_deg = 45;
    geometry::Beacon b2 = b1;
    b2.id = "B2";
    b2.y = 4.5;
    b2.yaw_deg = -45;
    // Values built in code skip the file checks; check placements the same way.
    for (const auto& b : {b1, b2}) {
      if (auto problem = geometry::check_beacon_placement(plan, b)) {
        std::cerr << b.id << ": " << *problem << "\n";
        return 2;
      }
    }
    beacons = {b1, b2};
  }
  const coverage::Scene scene(plan);
  const coverage::CoverageReport report = coverage::evaluate(scene, beacons);
  for (const auto& room : report.rooms) {
    std::cout << room.id << ": covered by two or more beacons " << room.covered_m2[1] << " m² of " << room.area_m2
              << " m², localizable " << room.localizable_fraction * 100.0 << " %\n";
  }
  return 0;
}
