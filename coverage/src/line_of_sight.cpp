#include "line_of_sight.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <cmath>

#include "sappo/geometry/region.hpp"

namespace sappo::coverage::detail {
namespace {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BgPoint = bg::model::point<double, 2, bg::cs::cartesian>;
using BgSegment = bg::model::segment<BgPoint>;
using BgBox = bg::model::box<BgPoint>;
using Entry = std::pair<BgBox, std::size_t>;

// Parameter t along p→q where it meets segment a→b, or a negative value when it does not
// (parallel segments never count: a grazing ray is not blocked).
double meet(Vec2 p, Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 r = q - p, s = b - a;
  const double den = geometry::cross(r, s);
  if (den == 0.0) return -1.0;
  const double t = geometry::cross(a - p, s) / den;
  const double u = geometry::cross(a - p, r) / den;
  if (t < 0.0 || t > 1.0 || u < 0.0 || u > 1.0) return -1.0;
  return t;
}

}  // namespace

struct WallIndex::Impl {
  std::vector<Segment> walls;
  bgi::rtree<Entry, bgi::quadratic<16>> tree;
};

WallIndex::WallIndex(const std::vector<Segment>& walls) : impl_(std::make_unique<Impl>()) {
  impl_->walls = walls;
  std::vector<Entry> entries;
  entries.reserve(walls.size());
  for (std::size_t i = 0; i < walls.size(); ++i) {
    const auto& w = walls[i];
    entries.push_back({BgBox(BgPoint(std::min(w.a.x, w.b.x), std::min(w.a.y, w.b.y)),
                             BgPoint(std::max(w.a.x, w.b.x), std::max(w.a.y, w.b.y))),
                       i});
  }
  impl_->tree = bgi::rtree<Entry, bgi::quadratic<16>>(entries.begin(), entries.end());
}

WallIndex::~WallIndex() = default;
WallIndex::WallIndex(WallIndex&&) noexcept = default;
WallIndex& WallIndex::operator=(WallIndex&&) noexcept = default;

bool WallIndex::blocked(Vec2 from, Vec2 to, double skip_m) const {
  const double len = geometry::distance(from, to);
  if (len == 0.0) return false;
  const double t_skip = skip_m / len;
  const BgSegment ray(BgPoint(from.x, from.y), BgPoint(to.x, to.y));
  for (auto it = impl_->tree.qbegin(bgi::intersects(ray)); it != impl_->tree.qend(); ++it) {
    const Segment& w = impl_->walls[it->second];
    const double t = meet(from, to, w.a, w.b);
    if (t > t_skip) return true;
  }
  return false;
}

std::optional<Segment> WallIndex::nearest(Vec2 p, double within) const {
  const BgBox box(BgPoint(p.x - within, p.y - within), BgPoint(p.x + within, p.y + within));
  std::optional<Segment> best;
  double best_d = within;
  for (auto it = impl_->tree.qbegin(bgi::intersects(box)); it != impl_->tree.qend(); ++it) {
    const Segment& w = impl_->walls[it->second];
    const double d = geometry::distance_to_segment(p, w);
    if (d <= best_d) {
      best_d = d;
      best = w;
    }
  }
  return best;
}

}  // namespace sappo::coverage::detail
