// Shared pieces of the `sappo` commands: errors that map to exit codes, input loading with
// messages on stderr, and the built-in example house.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "sappo/geometry/io.hpp"

namespace sappo::cli {

// Bad input or usage: the message goes to stderr and the tool exits with 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Global flags every command sees.
struct GlobalOptions {
  bool quiet = false;
};

// Loads a floor plan, or the built-in example house when `path` is empty. Warnings go to
// stderr; an error throws UsageError with the file, JSON path and rule.
geometry::FloorPlan load_floorplan_or_builtin(const std::string& path);
std::vector<geometry::Beacon> load_beacons_or_builtin(const std::string& path,
                                                      const geometry::FloorPlan& plan);

// Name the built-in example uses in messages.
inline constexpr const char* kBuiltinHouse = "(built-in example house)";
inline constexpr const char* kBuiltinBeacons = "(built-in example beacons)";

}  // namespace sappo::cli
