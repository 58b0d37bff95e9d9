#include "label_layout.hpp"

#include <algorithm>
#include <cmath>

namespace sappo::render::detail {

Box mark_around(const std::vector<Vec2>& drawn) {
  const Box b = geometry::bounds_of(drawn);
  return {{std::floor(b.min.x - 1), std::floor(b.min.y - 1)}, {std::ceil(b.max.x + 1), std::ceil(b.max.y + 1)}};
}

MarkBox as_mark(const std::string& beacon, const Box& box) {
  return {beacon, static_cast<int>(box.min.x), static_cast<int>(box.min.y), static_cast<int>(box.max.x),
          static_cast<int>(box.max.y)};
}

bool boxes_overlap(const Box& a, const Box& b) {
  return a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
}

double box_gap(const Box& a, const Box& b) {
  const double dx = std::max({0.0, b.min.x - a.max.x, a.min.x - b.max.x});
  const double dy = std::max({0.0, b.min.y - a.max.y, a.min.y - b.max.y});
  return std::hypot(dx, dy);
}

Vec2 nearest_on_box(const Box& box, Vec2 p) {
  return {std::clamp(p.x, box.min.x, box.max.x), std::clamp(p.y, box.min.y, box.max.y)};
}

bool LabelLayout::free(const Box& box) const {
  if (box.min.x < area_.min.x || box.min.y < area_.min.y || box.max.x > area_.max.x || box.max.y > area_.max.y) {
    return false;
  }
  return std::none_of(taken_.begin(), taken_.end(), [&](const Box& t) { return boxes_overlap(box, t); });
}

std::optional<Box> LabelLayout::place(Vec2 preferred, Vec2 anchor, double w, double h, double min_radius,
                                      double max_radius, double step) {
  auto box_at = [&](Vec2 c) {
    const Vec2 corner{std::round(c.x - w / 2), std::round(c.y - h / 2)};
    return Box{corner, {corner.x + w, corner.y + h}};
  };
  auto centre_of = [](const Box& b) { return 0.5 * (b.min + b.max); };
  const Box first = box_at(preferred);
  if (free(first)) {
    taken_.push_back(first);
    return first;
  }
  // Rings outwards; a ring of radius r holds no centre nearer `preferred` than
  // |r − |preferred − anchor||, so the search stops once that exceeds the best found.
  const double offset = geometry::distance(preferred, anchor);
  const double start = std::atan2(preferred.y - anchor.y, preferred.x - anchor.x);
  std::optional<Box> best;
  double best_d = 1e300;
  for (double r = std::max(0.0, min_radius); r <= max_radius + 1e-9; r += step) {
    if (std::fabs(r - offset) > best_d) {
      if (r > offset) break;
      continue;
    }
    const int n = r <= 0.0 ? 1 : std::max(24, static_cast<int>(std::ceil(2 * geometry::kPi * r / step)));
    for (int i = 0; i < n; ++i) {
      const double t = start + 2 * geometry::kPi * i / n;
      const Box b = box_at(anchor + r * Vec2{std::cos(t), std::sin(t)});
      const double d = geometry::distance(centre_of(b), preferred);
      if (d < best_d && free(b)) {
        best_d = d;
        best = b;
      }
    }
  }
  if (best) taken_.push_back(*best);
  return best;
}

std::optional<std::pair<Vec2, Vec2>> leader(Vec2 anchor, const Box& mark, const Box& label, double slack) {
  if (box_gap(mark, label) <= slack) return std::nullopt;
  const Vec2 q = nearest_on_box(label, anchor);
  const Vec2 d = q - anchor;
  // The line leaves the mark (anchor inside it) through the first face it crosses.
  double t = 1.0;
  if (d.x > 0) t = std::min(t, (mark.max.x - anchor.x) / d.x);
  if (d.x < 0) t = std::min(t, (mark.min.x - anchor.x) / d.x);
  if (d.y > 0) t = std::min(t, (mark.max.y - anchor.y) / d.y);
  if (d.y < 0) t = std::min(t, (mark.min.y - anchor.y) / d.y);
  return std::pair{anchor + std::clamp(t, 0.0, 1.0) * d, q};
}

}  // namespace sappo::render::detail
