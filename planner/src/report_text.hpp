// Number formatting shared by report.md's sections (internal header): geometry/text.hpp's.
#pragma once

#include <string>

#include "sappo/geometry/text.hpp"

namespace sappo::planner::detail {

using geometry::fixed;
inline std::string pct(double f) { return geometry::percent(f, 1); }
inline std::string metres(double v) { return fixed(v, 2) + " m"; }

}  // namespace sappo::planner::detail
