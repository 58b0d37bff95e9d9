// The public entry points: option checks, the renderer that keeps a context, the plan's maps.
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>

#include "limits.hpp"
#include "sappo/geometry/region.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/render/maps.hpp"
#include "views.hpp"

namespace sappo::render {

std::string_view to_string(Layer layer) {
  switch (layer) {
    case Layer::count:
      return "count";
    case Layer::hdop:
      return "hdop";
    case Layer::error:
      return "error";
  }
  return "count";
}

std::string_view to_string(View view) { return view == View::top ? "top" : "3d"; }

std::optional<Layer> parse_layer(std::string_view name) {
  for (const Layer l : {Layer::count, Layer::hdop, Layer::error}) {
    if (name == to_string(l)) return l;
  }
  return std::nullopt;
}

std::optional<View> parse_view(std::string_view name) {
  if (name == "top") return View::top;
  if (name == "3d") return View::perspective;
  return std::nullopt;
}

namespace {

Colour colour(Rgba c) { return {c.r, c.g, c.b}; }

}  // namespace

MapPalette map_palette() {
  MapPalette p;
  p.background = colour(palette::background);
  p.unreachable = colour(palette::unreachable);
  for (std::size_t k = 0; k < 4; ++k) p.count[k] = colour(palette::count[k]);
  p.few_beacons = colour(palette::few_beacons);
  p.poor_geometry = colour(palette::poor_geometry);
  p.hatch = colour(palette::hatch);
  p.wall = colour(palette::wall);
  p.closed_door = colour(palette::closed_door);
  p.beacon = colour(palette::beacon);
  return p;
}

Colour hdop_colour(double hdop, double hdop_max) { return colour(palette::for_hdop(hdop, hdop_max)); }

namespace {

// Bounds keep the supersampled drawing within what llvmpipe draws (16384 pixels a side) and
// a picture within what a person looks at.

int samples_for(const MapOptions& o) {
  if (o.supersample > 0) return o.supersample;
  return o.view == View::top ? 3 : 2;
}

}  // namespace

bool MapOptions::IsValid(geometry::FieldError* error) const {
  if (!detail::scale_ok(px_per_m, "px_per_m", error)) return false;
  if (width < 64 || width > detail::kMaxSide || height < 64 || height > detail::kMaxSide) {
    *error =
        geometry::FieldError{"width, height", "must be between 64 and " + std::to_string(detail::kMaxSide) + " pixels"};
    return false;
  }
  if (supersample < 0 || supersample > detail::kMaxSupersample) {
    *error =
        geometry::FieldError{"supersample", "must be 0 (automatic) or 1 to " + std::to_string(detail::kMaxSupersample)};
    return false;
  }
  if (font_dir.empty()) {
    *error = geometry::FieldError{"font_dir", "must name the directory holding DejaVuSans.ttf"};
    return false;
  }
  return true;
}

bool PlanMapOptions::IsValid(geometry::FieldError* error) const {
  MapOptions house;
  house.px_per_m = px_per_m;
  house.width = width_3d;
  house.height = height_3d;
  house.font_dir = font_dir;
  if (!house.IsValid(error)) return false;
  if (!detail::scale_ok(room_px_per_m, "room_px_per_m", error)) return false;
  return true;
}

struct MapRenderer::Impl {
  std::unique_ptr<RenderTarget> target;
  std::unique_ptr<Fonts> fonts;
  Scratch scratch;

  // The fonts of `font_dir` and a context, kept from the last picture when they serve.
  RenderedMap::Failure ready(const std::string& font_dir, std::string* error) {
    if (!fonts || fonts->dir() != font_dir) {
      fonts = Fonts::load(font_dir, error);
      if (!fonts) return RenderedMap::Failure::font;
    }
    if (!target) {
      target = make_osmesa_target(error);
      if (!target) return RenderedMap::Failure::backend;
    }
    return RenderedMap::Failure::none;
  }
};

RendererAccess::Parts RendererAccess::ready(MapRenderer& renderer, const std::string& font_dir,
                                            RenderedMap::Failure* failure, std::string* error) {
  MapRenderer::Impl& impl = *renderer.impl_;
  *failure = impl.ready(font_dir, error);
  if (*failure != RenderedMap::Failure::none) return {};
  return {impl.target.get(), impl.fonts.get(), &impl.scratch};
}

MapRenderer::MapRenderer(std::unique_ptr<RenderTarget> target) : impl_(std::make_unique<Impl>()) {
  impl_->target = std::move(target);
}
MapRenderer::~MapRenderer() = default;
MapRenderer::MapRenderer(MapRenderer&&) noexcept = default;
MapRenderer& MapRenderer::operator=(MapRenderer&&) noexcept = default;

RenderedMap RendererAccess::render(MapRenderer& renderer, const coverage::Scene& scene,
                                   std::span<const geometry::Beacon> beacons, const coverage::ExactCoverage& exact,
                                   const coverage::CoverageGrid& grid, const MapOptions& options,
                                   const TopOverlay* overlay, const coverage::CoverageReport* report) {
  MapRenderer::Impl& impl = *renderer.impl_;
  using Failure = RenderedMap::Failure;
  RenderedMap out;
  auto fail = [&](Failure why) {
    out.failure = why;
    return out;
  };
  if (geometry::FieldError why; !options.IsValid(&why)) {
    out.error = why.str();
    return fail(Failure::options);
  }
  if (options.room && *options.room >= scene.room_count()) {
    out.error = "room: index " + std::to_string(*options.room) + " beyond the floor plan's " +
                std::to_string(scene.room_count()) + " rooms";
    return fail(Failure::options);
  }
  // The coverage must belong to this scene and these beacons.
  if (exact.room_levels.size() != scene.room_count() || exact.beacon_regions.size() != beacons.size() ||
      grid.rooms.size() != scene.room_count()) {
    out.error = "the coverage given does not match the floor plan and beacons";
    return fail(Failure::options);
  }
  if (const Failure why = impl.ready(options.font_dir, &out.error); why != Failure::none) return fail(why);
  const coverage::CoverageReport own =
      report ? coverage::CoverageReport{} : coverage::summarize(scene, exact, grid, beacons, options.include_outdoor);
  const MapInputs in{scene, beacons, exact, grid, report ? *report : own, impl.scratch};
  out = options.view == View::top ? draw_top_view(*impl.target, *impl.fonts, in, options, samples_for(options), overlay)
                                  : draw_perspective_view(*impl.target, *impl.fonts, in, options, samples_for(options));
  if (!out.ok()) return out;
  out.png = encode_png(out.image);
  if (out.png.empty()) {
    out.error = "PNG encoding failed";
    return fail(Failure::backend);
  }
  return out;
}

RenderedMap MapRenderer::render(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                                const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                                const MapOptions& options) {
  return RendererAccess::render(*this, scene, beacons, exact, grid, options, nullptr);
}

RenderedMap render_map(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                       const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                       const MapOptions& options) {
  MapRenderer renderer;
  return renderer.render(scene, beacons, exact, grid, options);
}

std::vector<std::pair<std::string, std::string>> PlanMaps::named_bytes() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(files.size());
  for (const auto& f : files) out.emplace_back(f.name, f.bytes);
  return out;
}

bool PlanMaps::add(const std::string& stem, RenderedMap map) {
  if (!map.ok()) {
    failure = map.failure;
    error = stem + ".png: " + map.error;
    files.clear();
    return false;
  }
  files.push_back({stem + ".png", std::move(map.png)});
  files.push_back({stem + ".json", std::move(map.sidecar_json)});
  return true;
}

namespace {

std::string file_safe(const std::string& id) {
  std::string out = id;
  for (char& c : out) {
    const bool keep =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
    if (!keep) c = '_';
  }
  return out.empty() ? std::string("_") : out;
}

}  // namespace

std::optional<double> fitting_px_per_m(const geometry::Box& world, double wanted, int supersample) {
  const int ss = supersample > 0 ? supersample : 3;
  const double w = std::max(0.0, world.max.x - world.min.x), h = std::max(0.0, world.max.y - world.min.y);
  // The top view's layout (top_view.cpp): the map with its margins, the legend to its right,
  // the title above and a footer below; 64 pixels more each way for what the estimate leaves out.
  auto fits = [&](double s) {
    const double margin = std::round(std::max(24.0, 0.5 * s));
    const double width = 16.0 + w * s + 2.0 * margin + 2.0 + 28.0 + kLegendWidth + 16.0 + 64.0;
    const double height = 80.0 + std::max(h * s + 2.0 * margin + 2.0 + 40.0, 700.0) + 16.0 + 64.0;
    return std::max(width, height) * ss <= 16384.0;
  };
  if (!std::isfinite(wanted) || wanted < detail::kMinPxPerM) return std::nullopt;
  if (fits(wanted)) return wanted;
  if (!fits(detail::kMinPxPerM)) return std::nullopt;
  double lo = detail::kMinPxPerM, hi = wanted;  // fits(lo), not fits(hi)
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return std::max(detail::kMinPxPerM, std::floor(lo * 10.0) / 10.0);
}

geometry::Box house_box(const geometry::FloorPlan& plan) {
  geometry::Box world = geometry::Box::none();
  for (const auto& room : plan.rooms) world.extend(geometry::bounds_of(room.polygon));
  return world;
}

std::string map_size_text(const geometry::Box& world) {
  return geometry::fixed(world.max.x - world.min.x, 0) + " x " + geometry::fixed(world.max.y - world.min.y, 0) + " m";
}

PlanMaps render_plan_maps(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                          const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                          const PlanMapOptions& options) {
  PlanMaps out;
  if (geometry::FieldError why; !options.IsValid(&why)) {
    out.error = why.str();
    out.failure = RenderedMap::Failure::options;
    return out;
  }
  MapRenderer renderer;
  // The coverage was checked against the scene by the first map; a plan's maps share its report.
  std::optional<coverage::CoverageReport> report;
  auto add = [&](const std::string& stem, const MapOptions& map_options) {
    RenderedMap map = RendererAccess::render(renderer, scene, beacons, exact, grid, map_options, nullptr,
                                             report ? &*report : nullptr);
    if (map.ok() && !report) report = coverage::summarize(scene, exact, grid, beacons, options.include_outdoor);
    return out.add(stem, std::move(map));
  };
  // A top view at the largest scale that fits, or left out when none does; true when it may
  // be drawn (`o` adjusted).
  auto fit = [&](const std::string& what, MapOptions& o, std::vector<std::string> stems) {
    if (!options.fit) return true;
    const geometry::Box world =
        o.room ? geometry::bounds_of(scene.plan().rooms[*o.room].polygon) : house_box(scene.plan());
    const auto s = fitting_px_per_m(world, o.px_per_m, o.supersample);
    const std::string size = map_size_text(world);
    if (!s) {
      out.notes.push_back(what + ": left out; " + size + " does not fit in a picture even at 5 px/m");
      for (const auto& stem : stems) out.left_out.insert(out.left_out.end(), {stem + ".png", stem + ".json"});
      return false;
    }
    if (*s < o.px_per_m) {
      out.notes.push_back(what + ": drawn at " + geometry::fixed(*s, 1) + " px/m instead of " +
                          geometry::general(o.px_per_m) + ", the largest scale at which " + size +
                          " fits in a picture");
      o.px_per_m = *s;
    }
    return true;
  };
  MapOptions house;
  house.px_per_m = options.px_per_m;
  house.font_dir = options.font_dir;
  house.include_outdoor = options.include_outdoor;
  house.routes = options.routes;
  MapOptions top = house;
  if (fit("house_count.png, house_error.png", top, {"house_count", "house_error"})) {
    top.layer = Layer::count;
    if (!add("house_count", top)) return out;
    top.layer = Layer::error;
    if (!add("house_error", top)) return out;
  }
  MapOptions view = house;
  view.layer = Layer::count;
  view.view = View::perspective;
  view.width = options.width_3d;
  view.height = options.height_3d;
  if (!add("house_3d", view)) return out;
  if (!options.curve.empty()) {
    HouseCurveOptions curve;
    curve.target = options.target;
    curve.font_dir = options.font_dir;
    if (!out.add("house_curve", render_house_curve(renderer, options.curve, curve))) return out;
  }
  std::set<std::string> taken;
  for (std::size_t r = 0; r < scene.room_count(); ++r) {
    std::string stem = "room_" + file_safe(scene.plan().rooms[r].id);
    // Two ids that differ only in replaced characters still get two files.
    for (int k = 2; taken.count(stem); ++k)
      stem = "room_" + file_safe(scene.plan().rooms[r].id) + "_" + std::to_string(k);
    taken.insert(stem);
    MapOptions room = house;
    room.layer = options.room_layer;
    room.px_per_m = options.room_px_per_m;
    room.room = r;
    if (!fit(stem + ".png", room, {stem})) continue;
    if (!add(stem, room)) return out;
  }
  return out;
}

}  // namespace sappo::render
