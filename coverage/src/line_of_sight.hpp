// Fast segment-against-walls tests for point queries (internal header).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "sappo/geometry/types.hpp"

namespace sappo::coverage::detail {

using geometry::Segment;
using geometry::Vec2;

// Walls in a Boost.Geometry R-tree, so a ray meets only the few walls near it.
class WallIndex {
 public:
  explicit WallIndex(const std::vector<Segment>& walls);
  ~WallIndex();
  WallIndex(WallIndex&&) noexcept;
  WallIndex& operator=(WallIndex&&) noexcept;

  // True when the segment from → to meets a wall farther than skip_m from `from`. A wall
  // running along the segment (a grazing ray) does not block.
  bool blocked(Vec2 from, Vec2 to, double skip_m) const;

  // The wall nearest p within `within`, if any.
  std::optional<Segment> nearest(Vec2 p, double within) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sappo::coverage::detail
