// Number formatting shared by report.md's sections (internal header).
#pragma once

#include <cstdio>
#include <string>

namespace sappo::planner::detail {

inline std::string fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}
inline std::string pct(double f) { return fmt("%.1f", f * 100.0) + " %"; }
inline std::string metres(double v) { return fmt("%.2f", v) + " m"; }

}  // namespace sappo::planner::detail
