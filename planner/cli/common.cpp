#include "common.hpp"

#include <iostream>

namespace sappo::embedded {
const char* example_house();
const char* example_house_beacons();
}  // namespace sappo::embedded

namespace sappo::cli {
namespace {

template <class T>
T take(geometry::Loaded<T>&& loaded) {
  for (const auto& w : loaded.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
  if (!loaded.ok()) throw UsageError(loaded.error->str());
  return std::move(*loaded.value);
}

}  // namespace

geometry::FloorPlan load_floorplan_or_builtin(const std::string& path) {
  if (path.empty()) return take(geometry::parse_floorplan(embedded::example_house(), kBuiltinHouse));
  return take(geometry::load_floorplan(path));
}

std::vector<geometry::Beacon> load_beacons_or_builtin(const std::string& path,
                                                      const geometry::FloorPlan& plan) {
  if (path.empty()) {
    return take(geometry::parse_beacons(embedded::example_house_beacons(), kBuiltinBeacons, plan));
  }
  return take(geometry::load_beacons(path, plan));
}

}  // namespace sappo::cli
