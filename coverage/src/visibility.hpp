// Visibility polygons inside the walls (internal header; CGAL stays in visibility.cpp).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "sappo/geometry/types.hpp"

namespace sappo::coverage::detail {

using geometry::Ring;
using geometry::Segment;
using geometry::Vec2;

// Builds an exact CGAL arrangement of the walls once (overlapping shared walls merge, every
// crossing is computed exactly) and answers visibility queries with CGAL's
// Triangular_expansion_visibility_2, regularised so that no needles remain.
class VisibilityIndex {
 public:
  explicit VisibilityIndex(const std::vector<Segment>& walls);
  ~VisibilityIndex();
  VisibilityIndex(const VisibilityIndex&) = delete;
  VisibilityIndex& operator=(const VisibilityIndex&) = delete;

  // The region visible from `from`. A point within `on_wall_m` of a wall is taken to hang on
  // it: it is projected exactly onto the wall and the side it faces (`facing`, a direction) picks
  // the room it sees; at a corner, the wedge containing `facing`. Nullopt outside every room.
  // Safe to call from several threads.
  // In a corner (within on_wall_m of a wall's end) the polygon is what the point corner_nudge_m
  // from the corner towards `facing` sees: where the beacon's rays start (Scene::sight_origin).
  std::optional<Ring> visible_polygon(Vec2 from, Vec2 facing, double on_wall_m, double corner_nudge_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sappo::coverage::detail
