// The floor layers as texels: the engine's exact regions rasterised at the drawing's samples.
//
// Filling the k-level regions with the stencil (thousands of vertices each, at nine samples a
// pixel) cost llvmpipe five times more than everything else in a map; the coverage engine's
// own scanline rasteriser gives the same samples, by the same rule as its grid, for a few
// milliseconds, and GL draws the result as one texture.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "views.hpp"

namespace sappo::render {
namespace {

using coverage::GridSpec;

// Copies each known cell's value into unknown neighbours, three rings deep, neighbours in a
// fixed order so that every run gives the same field.
template <class T>
void grow(const GridSpec& g, std::vector<T>& value, std::vector<std::uint8_t>& known) {
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<std::uint8_t> next = known;
    for (int j = 0; j < g.ny; ++j) {
      for (int i = 0; i < g.nx; ++i) {
        const std::size_t c = g.index(i, j);
        if (known[c]) continue;
        const int di[] = {-1, 1, 0, 0}, dj[] = {0, 0, -1, 1};
        for (int k = 0; k < 4; ++k) {
          const int a = i + di[k], b = j + dj[k];
          if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
          const std::size_t o = g.index(a, b);
          if (!known[o]) continue;
          value[c] = value[o];
          next[c] = 1;
          break;
        }
      }
    }
    known.swap(next);
  }
}

// HDOP where two or more beacons hear the cell centre, grown into the cells around so that
// the samples just inside the exact two-beacon region, whose nearest centres lie outside it,
// interpolate between real values. NaN where nothing is known.
// Over `window` (a part of the house grid: a map needs only the cells under it, so a house of
// 200 rooms is not walked for each of its 200 room maps); a window reaching 4 cells beyond the
// samples gives them the values the whole grid would (growing looks 3 cells away, bilinear 1).
std::vector<float> hdop_field(const coverage::CoverageGrid& g, const GridSpec& window) {
  const std::size_t n = window.size();
  std::vector<float> value(n, std::numeric_limits<float>::quiet_NaN());
  std::vector<std::uint8_t> known(n, 0);
  for (int j = 0; j < window.ny; ++j) {
    for (int i = 0; i < window.nx; ++i) {
      const auto cell = g.at(g.grid.index(window.i0 + i, window.j0 + j));
      const std::size_t c = window.index(i, j);
      if (cell.room >= 0 && cell.navigable && cell.count >= 2) {
        value[c] = cell.hdop;  // +inf where the geometry is singular: poor geometry
        known[c] = 1;
      }
    }
  }
  grow(window, value, known);
  return value;
}

// For each sample column (or row): the coverage cell column (row) under its centre, or −1;
// and for interpolation the cell centre at or before it (`first`, clamped so that first + 1
// exists) with the sample's fraction of the way to the next.
struct CellLine {
  int cell = -1;
  int first = 0;
  double fraction = 0.0;
};
std::vector<CellLine> cell_lines(double sample_origin, double sample_cell, int samples, double grid_origin,
                                 double grid_cell, int cells) {
  std::vector<CellLine> out(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double u = (sample_origin + (k + 0.5) * sample_cell - grid_origin) / grid_cell;
    const int c = static_cast<int>(std::floor(u));
    const int first = std::clamp(static_cast<int>(std::floor(u - 0.5)), 0, std::max(cells - 2, 0));
    out[static_cast<std::size_t>(k)] = {c >= 0 && c < cells ? c : -1, first, std::clamp(u - 0.5 - first, 0.0, 1.0)};
  }
  return out;
}

// The window of the house grid `cg` that samples on `col` × `row` read, 4 cells more each side
// (hdop_field); offsets relative to the house grid, whose own i0/j0 are 0.
GridSpec read_window(const GridSpec& cg, const std::vector<CellLine>& col, const std::vector<CellLine>& row) {
  int a0 = cg.nx, a1 = -1, b0 = cg.ny, b1 = -1;
  for (const auto& x : col) {
    a0 = std::min({a0, x.first, x.cell < 0 ? a0 : x.cell});
    a1 = std::max({a1, x.first + 1, x.cell});
  }
  for (const auto& y : row) {
    b0 = std::min({b0, y.first, y.cell < 0 ? b0 : y.cell});
    b1 = std::max({b1, y.first + 1, y.cell});
  }
  a0 = std::max(0, a0 - 4);
  b0 = std::max(0, b0 - 4);
  a1 = std::min(cg.nx - 1, a1 + 4);
  b1 = std::min(cg.ny - 1, b1 + 4);
  GridSpec window;
  window.i0 = a0;
  window.j0 = b0;
  window.nx = std::max(0, a1 - a0 + 1);
  window.ny = std::max(0, b1 - b0 + 1);
  return window;
}

// The samples under a box: a sub-grid of the same lattice, its first column and row on the
// full grid (not in the sub-grid's own i0/j0, which coverage::rasterize reads).
struct SubGrid {
  GridSpec grid;
  int i0 = 0, j0 = 0;
};
std::optional<SubGrid> samples_under(const GridSpec& samples, const geometry::Box& b) {
  const int i0 = std::clamp(static_cast<int>(std::floor((b.min.x - samples.origin.x) / samples.cell)), 0, samples.nx);
  const int i1 = std::clamp(static_cast<int>(std::ceil((b.max.x - samples.origin.x) / samples.cell)), 0, samples.nx);
  const int j0 = std::clamp(static_cast<int>(std::floor((b.min.y - samples.origin.y) / samples.cell)), 0, samples.ny);
  const int j1 = std::clamp(static_cast<int>(std::ceil((b.max.y - samples.origin.y) / samples.cell)), 0, samples.ny);
  if (i1 <= i0 || j1 <= j0) return std::nullopt;
  SubGrid sub;
  sub.grid.origin = {samples.origin.x + i0 * samples.cell, samples.origin.y + j0 * samples.cell};
  sub.grid.cell = samples.cell;
  sub.grid.nx = i1 - i0;
  sub.grid.ny = j1 - j0;
  sub.i0 = i0;
  sub.j0 = j0;
  return sub;
}

}  // namespace

void floor_texels(const MapInputs& in, Layer layer, const GridSpec& samples, int hatch_period, int hatch_width,
                  Rgba outside, std::vector<Rgba>& out) {
  out.assign(samples.size(), outside);
  const auto& cg = in.grid.grid;
  const auto col = cell_lines(samples.origin.x, samples.cell, samples.nx, cg.origin.x, cg.cell, cg.nx);
  const auto row = cell_lines(samples.origin.y, samples.cell, samples.ny, cg.origin.y, cg.cell, cg.ny);
  auto cell_at = [&](int i, int j) -> long {
    const int a = col[static_cast<std::size_t>(i)].cell, b = row[static_cast<std::size_t>(j)].cell;
    return a < 0 || b < 0 ? -1 : static_cast<long>(cg.index(a, b));
  };
  const double hdop_max = in.scene.system().hdop_max;
  const GridSpec window = read_window(cg, col, row);
  const std::vector<float> hdop = layer == Layer::count ? std::vector<float>() : hdop_field(in.grid, window);
  // HDOP at house-grid cell (a, b), in the window.
  auto hdop_of = [&](int a, int b) { return hdop[window.index(a - window.i0, b - window.j0)]; };
  auto hdop_cell = [&](long c) {
    const auto nx = static_cast<long>(cg.nx);
    return hdop_of(static_cast<int>(c % nx), static_cast<int>(c / nx));
  };
  // HDOP at a sample, bilinear between the four cell centres around it (a smooth HDOP = max
  // contour at any scale); the nearest known value where a neighbour is unknown.
  auto hdop_at = [&](int i, int j, long nearest) {
    const CellLine& x = col[static_cast<std::size_t>(i)];
    const CellLine& y = row[static_cast<std::size_t>(j)];
    if (cg.nx < 2 || cg.ny < 2) return static_cast<double>(hdop_cell(nearest));
    const double h00 = hdop_of(x.first, y.first), h10 = hdop_of(x.first + 1, y.first);
    const double h01 = hdop_of(x.first, y.first + 1), h11 = hdop_of(x.first + 1, y.first + 1);
    if (!(std::isfinite(h00) && std::isfinite(h10) && std::isfinite(h01) && std::isfinite(h11))) {
      return static_cast<double>(hdop_cell(nearest));
    }
    const double fu = x.fraction, fv = y.fraction;
    return (h00 * (1 - fu) + h10 * fu) * (1 - fv) + (h01 * (1 - fu) + h11 * fu) * fv;
  };
  // Asked only of the rooms under the samples (grid.rooms is in room order): a room map of a
  // large building must not read every room's cells.
  auto has_ambiguity = [&](std::size_t r) {
    const coverage::RoomCells& rc = in.grid.rooms[r];
    for (std::size_t c = 0; c < rc.ambiguous.size(); ++c) {
      if (rc.ambiguous[c] && rc.mine.test(c)) return true;
    }
    return false;
  };

  for (std::size_t r = 0; r < in.scene.room_count(); ++r) {
    const std::optional<SubGrid> under = samples_under(samples, in.scene.room_region(r).bounds());
    if (!under) continue;
    const GridSpec& sub = under->grid;
    const int i0 = under->i0, j0 = under->j0;
    // Calls paint(texel, i, j) for the samples inside the region, (i, j) on the full grid.
    auto each = [&](const geometry::Region& region, auto&& paint) {
      if (region.empty()) return;
      const coverage::CellMask mask = coverage::rasterize(region, sub);
      std::size_t k = 0;
      for (int j = 0; j < sub.ny; ++j) {
        Rgba* line = &out[samples.index(i0, j0 + j)];
        for (int i = 0; i < sub.nx; ++i, ++k) {
          if (mask.test(k)) paint(line[i], i0 + i, j0 + j);
        }
      }
    };
    auto flat = [](Rgba c) { return [c](Rgba& texel, int, int) { texel = c; }; };
    each(in.scene.room_region(r), flat(palette::unreachable));
    const geometry::Region& navigable = in.scene.navigable(r);
    if (layer == Layer::count) {
      each(navigable, flat(palette::count[0]));
      for (std::size_t k = 0; k < 3; ++k) each(in.exact.room_levels[r][k], flat(palette::count[k + 1]));
    } else {
      // Fewer than two beacons: exact, from the k-levels. Within two: the grid's verdicts.
      each(navigable, flat(palette::few_beacons));
      each(in.exact.room_levels[r][1], [&](Rgba& texel, int i, int j) {
        const long c = cell_at(i, j);
        if (c < 0 || std::isnan(hdop_cell(c))) return;
        if (in.grid.at(static_cast<std::size_t>(c)).ambiguous) {
          texel = palette::ambiguous_base;
          return;
        }
        // Inside the exact k ≥ 2 level of the navigable region, with the HDOP interpolated to
        // the sample: the engine's rule (localizable.hpp) at the map's resolution.
        const double h = hdop_at(i, j, c);
        texel = coverage::is_localizable(2, true, false, h, hdop_max) ? palette::for_hdop(h, hdop_max)
                                                                      : palette::poor_geometry;
      });
    }
    if (hatch_period > 0 && has_ambiguity(r)) {
      // Lines along i − j = const run "/" on the page (j counts up the page).
      each(navigable, [&](Rgba& texel, int i, int j) {
        if (((i - j) % hatch_period + hatch_period) % hatch_period >= hatch_width) return;
        const long c = cell_at(i, j);
        if (c >= 0 && in.grid.at(static_cast<std::size_t>(c)).ambiguous) texel = palette::hatch;
      });
    }
  }
}

}  // namespace sappo::render
