// Random floor plans and beacon sets for the differential tests of the engines (issue: numbers a
// user can bet beacons on). A scene is built as JSON and goes through the real loaders, so every
// scene is one a user could have written; what the loaders refuse is drawn again.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "sappo/geometry/floorplan.hpp"

namespace sappo::test {

// Portable random numbers: std's distributions differ between standard libraries, so a scene
// drawn from a seed must not depend on them.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : state_(seed * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull) {}
  std::uint64_t next();                  // splitmix64
  double uniform(double lo, double hi);  // [lo, hi)
  int integer(int lo, int hi);           // [lo, hi]
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  template <class T>
  const T& pick(const std::vector<T>& items) {
    return items[static_cast<std::size_t>(integer(0, static_cast<int>(items.size()) - 1))];
  }

 private:
  std::uint64_t state_;
};

struct GeneratedScene {
  std::uint64_t seed = 0;
  std::string layout;  // "rect", "L", "corridor", "row"
  nlohmann::json floorplan;
  nlohmann::json beacons;  // the "beacons" array of a sappo-beacons file
  geometry::FloorPlan plan;
  std::vector<geometry::Beacon> loaded_beacons;
  int attempts = 0;  // drawings the loaders refused before this one
};

// Always the same scene for the same seed.
GeneratedScene generate_scene(std::uint64_t seed);

// A scene loaded back from its JSON (a regression record: {"seed", "floorplan", "beacons"}).
GeneratedScene scene_from_json(const nlohmann::json& record);
nlohmann::json scene_to_json(const GeneratedScene& scene);

}  // namespace sappo::test
