// The bounds every map's options are checked against (internal): what llvmpipe draws in
// reasonable time and memory, and what a person looks at.
#pragma once

#include <cmath>
#include <string>

#include "sappo/geometry/result.hpp"

namespace sappo::render::detail {

inline constexpr double kMinPxPerM = 5.0;
inline constexpr double kMaxPxPerM = 400.0;
inline constexpr int kMaxSide = 4096;
inline constexpr int kMaxSupersample = 4;

// A top view's scale, pixels per metre, for the field `field`.
inline bool scale_ok(double px_per_m, const char* field, geometry::FieldError* error) {
  if (std::isfinite(px_per_m) && px_per_m >= kMinPxPerM && px_per_m <= kMaxPxPerM) return true;
  if (error) *error = {field, "must be between 5 and " + std::to_string(static_cast<int>(kMaxPxPerM))};
  return false;
}

}  // namespace sappo::render::detail
