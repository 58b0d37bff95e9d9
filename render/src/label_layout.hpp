// Where labels go on a map (internal header): none over another label, a room's name or a
// beacon's symbol. A label keeps its own place when that is free, else moves to the nearest
// free place around what it names, and a leader line then ties it back.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "sappo/geometry/types.hpp"
#include "sappo/render/maps.hpp"

namespace sappo::render::detail {

using geometry::Box;
using geometry::Vec2;

// The box a beacon's symbol keeps clear: its drawn points' bounds, a pixel wider all round,
// out to whole pixels. Both views use it, so that the maps' `marks` mean the same.
Box mark_around(const std::vector<Vec2>& drawn);
// The same as a RenderedMap records it.
MarkBox as_mark(const std::string& beacon, const Box& box);

// Whether two boxes share more than an edge.
bool boxes_overlap(const Box& a, const Box& b);
// The shortest distance between two boxes (0 when they touch or overlap).
double box_gap(const Box& a, const Box& b);
// The point of `box` nearest `p`.
Vec2 nearest_on_box(const Box& box, Vec2 p);

class LabelLayout {
 public:
  // Labels must lie inside `area` (the map); nothing is taken yet.
  explicit LabelLayout(Box area) : area_(area) {}

  // Something labels must not cover: a beacon's symbol, a label placed by other means.
  void take(const Box& box) { taken_.push_back(box); }
  // Inside the area and over nothing taken.
  bool free(const Box& box) const;
  const std::vector<Box>& taken() const { return taken_; }

  // A w × h box (whole pixels: its corner is rounded) centred at `preferred` when that is free;
  // else the free box whose centre lies nearest `preferred`, among centres on rings round
  // `anchor` from `min_radius` to `max_radius`, `step` pixels apart along and across the rings.
  // Nothing when none is free. The box found is taken.
  std::optional<Box> place(Vec2 preferred, Vec2 anchor, double w, double h, double min_radius, double max_radius,
                           double step = 3.0);

 private:
  Box area_;
  std::vector<Box> taken_;
};

// The ends of a leader line from `mark` (the box of what a label names; a point for a room)
// towards `anchor` inside it, out to the nearest point of `label`: it starts where the line
// from `anchor` leaves the mark. Nothing when the label is within `slack` pixels of the mark,
// so that it still reads as the mark's.
std::optional<std::pair<Vec2, Vec2>> leader(Vec2 anchor, const Box& mark, const Box& label, double slack = 4.0);

}  // namespace sappo::render::detail
