// The long differential run, by hand (not in CTest): thousands of random scenes against the
// definition, failures printed as regression records for tests/data/differential_regressions.json.
//   differential_run [--scenes N] [--first SEED] [--cell M] [--model sector|beam]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>

#include <string>

#include "differential.hpp"

int main(int argc, char** argv) {
  long scenes = 1000;
  std::uint64_t first = 100000;
  sappo::test::DifferentialOptions options;
  std::string model;  // --model beam: the scenes heard by SPEC §14's link model
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scenes"))
      scenes = std::atol(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--first"))
      first = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--cell"))
      options.cell_m = std::atof(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--model"))
      model = argv[i + 1];
    else {
      std::cerr << "usage: differential_run [--scenes N] [--first SEED] [--cell M] [--model sector|beam]\n";
      return 2;
    }
  }
  const auto start = std::chrono::steady_clock::now();
  long failed = 0, samples = 0, rooms = 0;
  // How close the agreement came to the bars: the worst area difference as a share of its bar,
  // and the worst share difference.
  double worst_area = 0.0, worst_share = 0.0;
  for (long k = 0; k < scenes; ++k) {
    auto scene = sappo::test::generate_scene(first + static_cast<std::uint64_t>(k));
    if (!model.empty()) {
      scene.plan.system.hearing_model = *sappo::geometry::hearing_model_named(model);
      scene.floorplan["system"]["hearing_model"] = model;
    }
    const auto r = sappo::test::compare_with_definition(scene, options);
    samples += r.samples;
    for (const auto& room : r.rooms) {
      ++rooms;
      auto area = [&](double e, double f) {
        worst_area =
            std::max(worst_area, std::abs(e - f) / std::max(options.area_relative * e, options.area_absolute_m2));
      };
      area(room.navigable_exact, room.navigable_reference);
      for (int l = 0; l < 3; ++l) area(room.covered_exact[l], room.covered_reference[l]);
      if (room.navigable_exact >= options.min_share_area_m2) {
        worst_share = std::max(worst_share, std::abs(room.share_grid - room.share_reference));
      }
    }
    if (r.ok()) continue;
    ++failed;
    std::cout << "scene " << scene.seed << " (" << scene.layout << "):\n";
    for (const auto& p : r.problems) std::cout << "  " << p << "\n";
    std::cout << "  record: " << sappo::test::scene_to_json(scene).dump() << "\n";
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << scenes << " scenes (" << rooms << " rooms) from seed " << first << ", " << samples << " samples, "
            << failed << " disagree; worst area difference " << worst_area << " of its bar, worst share difference "
            << worst_share << "; " << s << " s\n";
  return failed ? 1 : 0;
}
