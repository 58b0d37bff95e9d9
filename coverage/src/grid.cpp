#include "sappo/coverage/grid.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace sappo::coverage {

std::optional<std::size_t> GridSpec::cell_of(Vec2 p) const {
  const double fi = std::floor((p.x - origin.x) / cell) - i0;
  const double fj = std::floor((p.y - origin.y) / cell) - j0;
  if (fi < 0 || fj < 0 || fi >= nx || fj >= ny) return std::nullopt;
  return index(static_cast<int>(fi), static_cast<int>(fj));
}

GridSpec grid_covering(const Box& box, double cell) {
  GridSpec g;
  g.cell = cell;
  if (box.empty()) return g;
  const double x0 = std::floor(box.min.x / cell) * cell;
  const double y0 = std::floor(box.min.y / cell) * cell;
  g.origin = {x0, y0};
  g.nx = std::max(1, static_cast<int>(std::ceil((box.max.x - x0) / cell - 1e-9)));
  g.ny = std::max(1, static_cast<int>(std::ceil((box.max.y - y0) / cell - 1e-9)));
  return g;
}

void CellMask::set_range(std::size_t begin, std::size_t end) {
  while (begin < end && (begin & 63)) set(begin++);
  while (begin + 64 <= end) {
    words_[begin >> 6] = ~std::uint64_t{0};
    begin += 64;
  }
  while (begin < end) set(begin++);
}

std::size_t CellMask::count() const {
  std::size_t n = 0;
  for (auto w : words_) n += static_cast<std::size_t>(std::popcount(w));
  return n;
}

CellMask rasterize(const geometry::Region& region, const GridSpec& grid) {
  CellMask mask(grid.size());
  if (region.empty() || grid.size() == 0) return mask;
  struct Crossing {
    int row;
    double x;
    int winding;
  };
  std::vector<Crossing> crossings;
  const double c = grid.cell;
  for (const auto& path : region.paths()) {
    for (std::size_t k = 0, n = path.size(); k < n; ++k) {
      const Vec2 a = geometry::from_fixed(path[k]);
      const Vec2 b = geometry::from_fixed(path[(k + 1) % n]);
      if (a.y == b.y) continue;
      const Vec2 lo = a.y < b.y ? a : b, hi = a.y < b.y ? b : a;
      // Rows whose centre y lies in [lo.y, hi.y), counted on the lattice, then in this grid.
      const double fj0 = std::ceil((lo.y - grid.origin.y) / c - 0.5) - grid.j0;
      const double fj1 = std::ceil((hi.y - grid.origin.y) / c - 0.5) - 1 - grid.j0;
      if (fj1 < 0 || fj0 > grid.ny - 1) continue;
      const int j0 = static_cast<int>(std::max(fj0, 0.0));
      const int j1 = static_cast<int>(std::min(fj1, static_cast<double>(grid.ny - 1)));
      const int w = b.y > a.y ? 1 : -1;
      for (int j = j0; j <= j1; ++j) {
        const double y = grid.origin.y + ((grid.j0 + j) + 0.5) * c;
        const double x = lo.x + (y - lo.y) * (hi.x - lo.x) / (hi.y - lo.y);
        crossings.push_back({j, x, w});
      }
    }
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const Crossing& p, const Crossing& q) { return p.row != q.row ? p.row < q.row : p.x < q.x; });
  for (std::size_t s = 0; s < crossings.size();) {
    std::size_t e = s;
    while (e < crossings.size() && crossings[e].row == crossings[s].row) ++e;
    const int row = crossings[s].row;
    int winding = 0;
    for (std::size_t k = s; k + 1 < e; ++k) {
      winding += crossings[k].winding;
      if (winding == 0) continue;
      // Cells whose centre x lies in [x_k, x_{k+1}).
      const double fi0 = std::ceil((crossings[k].x - grid.origin.x) / c - 0.5) - grid.i0;
      const double fi1 = std::ceil((crossings[k + 1].x - grid.origin.x) / c - 0.5) - grid.i0;
      const int i0 = static_cast<int>(std::clamp(fi0, 0.0, static_cast<double>(grid.nx)));
      const int i1 = static_cast<int>(std::clamp(fi1, 0.0, static_cast<double>(grid.nx)));
      if (i1 > i0) mask.set_range(grid.index(i0, row), grid.index(i1, row));
    }
    s = e;
  }
  return mask;
}

}  // namespace sappo::coverage
