// Rounding for what people read: the installer's millimetres, plan.json's findings
// (internal header).
#pragma once

#include <cmath>

namespace sappo::planner::detail {

// Dividing by a power of ten gives the double nearest the decimal (clean JSON numbers).
inline double round_to(double v, double step) {
  const double scale = std::round(1.0 / step);
  return std::round(v * scale) / scale;
}

}  // namespace sappo::planner::detail
