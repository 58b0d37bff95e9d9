// The floor layers as texels: the engine's exact regions rasterised at the drawing's samples.
//
// Filling the k-level regions with the stencil (thousands of vertices each, at nine samples a
// pixel) cost llvmpipe five times more than everything else in a map; the coverage engine's
// own scanline rasteriser gives the same samples, by the same rule as its grid, for a few
// milliseconds, and GL draws the result as one texture.
#include <algorithm>
#include <cmath>

#include "views.hpp"

namespace sappo::render {
namespace {

using coverage::GridSpec;

// Colour of each coverage cell for the hdop and error layers. Cells outside the navigable
// region take the colour of a navigable neighbour (up to three cells away), so that a sample
// inside the exact region but nearest to a cell just outside it never shows a foreign colour.
std::vector<Rgba> cell_colours(const coverage::CoverageGrid& g, double hdop_max) {
  const std::size_t n = g.grid.size();
  std::vector<Rgba> colour(n, palette::few_beacons);
  std::vector<std::uint8_t> known(n, 0);
  for (std::size_t c = 0; c < n; ++c) {
    if (g.room[c] < 0 || !g.navigable[c]) continue;
    known[c] = 1;
    if (g.localizable[c]) colour[c] = palette::for_hdop(static_cast<double>(g.hdop[c]), hdop_max);
    else if (g.ambiguous[c]) colour[c] = palette::ambiguous_base;
    else if (g.count[c] < 2) colour[c] = palette::few_beacons;
    else colour[c] = palette::poor_geometry;
  }
  const int nx = g.grid.nx, ny = g.grid.ny;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<std::uint8_t> next = known;
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const std::size_t c = g.grid.index(i, j);
        if (known[c]) continue;
        const int di[] = {-1, 1, 0, 0}, dj[] = {0, 0, -1, 1};  // a fixed order: same result every run
        for (int k = 0; k < 4; ++k) {
          const int a = i + di[k], b = j + dj[k];
          if (a < 0 || b < 0 || a >= nx || b >= ny) continue;
          const std::size_t o = g.grid.index(a, b);
          if (!known[o]) continue;
          colour[c] = colour[o];
          next[c] = 1;
          break;
        }
      }
    }
    known.swap(next);
  }
  return colour;
}

// For each sample column (or row), the coverage cell column (row) under its centre, or −1.
std::vector<int> cell_lines(double sample_origin, double sample_cell, int samples, double grid_origin,
                            double grid_cell, int cells) {
  std::vector<int> out(static_cast<std::size_t>(samples));
  for (int k = 0; k < samples; ++k) {
    const double at = sample_origin + (k + 0.5) * sample_cell;
    const int c = static_cast<int>(std::floor((at - grid_origin) / grid_cell));
    out[static_cast<std::size_t>(k)] = c >= 0 && c < cells ? c : -1;
  }
  return out;
}

}  // namespace

std::vector<Rgba> floor_texels(const MapInputs& in, Layer layer, const GridSpec& samples, int hatch_period,
                               int hatch_width, Rgba outside) {
  std::vector<Rgba> out(samples.size(), outside);
  const auto& cg = in.grid.grid;
  const std::vector<int> col = cell_lines(samples.origin.x, samples.cell, samples.nx, cg.origin.x, cg.cell, cg.nx);
  const std::vector<int> row = cell_lines(samples.origin.y, samples.cell, samples.ny, cg.origin.y, cg.cell, cg.ny);
  auto cell_at = [&](int i, int j) -> long {
    const int a = col[static_cast<std::size_t>(i)], b = row[static_cast<std::size_t>(j)];
    return a < 0 || b < 0 ? -1 : static_cast<long>(cg.index(a, b));
  };
  const std::vector<Rgba> cells = layer == Layer::count ? std::vector<Rgba>() : cell_colours(in.grid, in.scene.system().hdop_max);

  std::vector<std::uint8_t> ambiguous_rooms(in.scene.room_count(), 0);
  for (std::size_t c = 0; c < cg.size(); ++c) {
    if (in.grid.ambiguous[c] && in.grid.room[c] >= 0) ambiguous_rooms[static_cast<std::size_t>(in.grid.room[c])] = 1;
  }

  for (std::size_t r = 0; r < in.scene.room_count(); ++r) {
    // Only the samples under the room's box: a sub-grid of the same lattice.
    const geometry::Box b = in.scene.room_region(r).bounds();
    const int i0 = std::clamp(static_cast<int>(std::floor((b.min.x - samples.origin.x) / samples.cell)), 0, samples.nx);
    const int i1 = std::clamp(static_cast<int>(std::ceil((b.max.x - samples.origin.x) / samples.cell)), 0, samples.nx);
    const int j0 = std::clamp(static_cast<int>(std::floor((b.min.y - samples.origin.y) / samples.cell)), 0, samples.ny);
    const int j1 = std::clamp(static_cast<int>(std::ceil((b.max.y - samples.origin.y) / samples.cell)), 0, samples.ny);
    if (i1 <= i0 || j1 <= j0) continue;
    GridSpec sub;
    sub.origin = {samples.origin.x + i0 * samples.cell, samples.origin.y + j0 * samples.cell};
    sub.cell = samples.cell;
    sub.nx = i1 - i0;
    sub.ny = j1 - j0;
    // Calls paint(colour&, i, j) for the samples inside the region, (i, j) on the full grid.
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
      each(navigable, [&](Rgba& texel, int i, int j) {
        const long c = cell_at(i, j);
        texel = c < 0 ? palette::few_beacons : cells[static_cast<std::size_t>(c)];
      });
    }
    if (hatch_period > 0 && ambiguous_rooms[r]) {
      // Lines along i − j = const run "/" on the page (j counts up the page).
      each(navigable, [&](Rgba& texel, int i, int j) {
        if (((i - j) % hatch_period + hatch_period) % hatch_period >= hatch_width) return;
        const long c = cell_at(i, j);
        if (c >= 0 && in.grid.ambiguous[static_cast<std::size_t>(c)]) texel = palette::hatch;
      });
    }
  }
  return out;
}

}  // namespace sappo::render
