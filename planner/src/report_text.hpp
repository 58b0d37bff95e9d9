// Number formatting shared by report.md's sections (internal header): geometry/text.hpp's.
#pragma once

#include <ostream>
#include <string>

#include "sappo/geometry/floorplan.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::planner::detail {

using geometry::fixed;
inline std::string pct(double f) { return geometry::percent(f, 1); }
inline std::string metres(double v) { return fixed(v, 2) + " m"; }

// A name as the user wrote it, safe in a Markdown line or table cell: control characters
// escaped (the readers refuse them, but a plan made in memory is not read), '|' kept literal.
inline std::string md_text(const std::string& name) {
  std::string out;
  for (const char c : geometry::printable(name)) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

inline std::string room_name(const geometry::FloorPlan& plan, const std::string& id) {
  const int i = plan.room_index(id);
  return md_text(i >= 0 ? plan.rooms[static_cast<std::size_t>(i)].name : id);
}

}  // namespace sappo::planner::detail

namespace sappo::planner {
struct PlanResult;
}

namespace sappo::planner::detail {

// report.md's sections for a whole-house plan (report_house.cpp), and the per-room plan's
// pointer to it.
void write_house_summary(std::ostream& md, const PlanResult& plan);
void write_house_rooms(std::ostream& md, const PlanResult& plan);
void write_serving(std::ostream& md, const PlanResult& plan);
void write_routes(std::ostream& md, const PlanResult& plan);
void write_house_curve(std::ostream& md, const PlanResult& plan);
void write_neighbours_hint(std::ostream& md, const PlanResult& plan);

}  // namespace sappo::planner::detail
