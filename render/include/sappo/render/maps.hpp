// Coverage maps (SPEC §9): what a person looks at before reading the numbers.
//
// A top view is an orthographic plan of the house: the floor coloured by a layer, walls, doors,
// obstacles shaded by height, each beacon with its arc and blind zone, room names, beacon ids,
// a legend, a 1 m scale bar and a title. Beside it goes a JSON sidecar with the world-to-pixel
// transform, so a point in metres can be found in the picture. The 3D view shows the same
// house in perspective with walls to the ceiling and the beacons' emission cones.
//
// Inputs are the coverage engine's results; nothing is recomputed here. The grid must cover
// the whole house (coverage_grid without only_room).
#pragma once

#include "sappo/geometry/result.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "sappo/coverage/coverage.hpp"
#include "sappo/render/image.hpp"
#include "sappo/render/target.hpp"

namespace sappo::render {

// What colours the floor.
enum class Layer {
  count,  // k(p): beacons hearing the robot, discrete palette 0, 1, 2, 3+
  hdop,   // HDOP on viridis where localizable
  error,  // expected 1σ error in mm (HDOP · c · σ_t) on viridis where localizable
};
enum class View { top, perspective };

std::string_view to_string(Layer layer);
std::string_view to_string(View view);  // "top", "3d"
std::optional<Layer> parse_layer(std::string_view name);
std::optional<View> parse_view(std::string_view name);

// The flat colours a top view paints, so that a program can read a map back (the tests do):
// a pixel wholly inside one area has exactly that area's colour.
struct Colour {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(Colour, Colour) = default;
};
struct MapPalette {
  Colour background;            // outside the house
  Colour unreachable;           // in a room, beyond the robot's reach
  std::array<Colour, 4> count;  // layer count: heard by 0, 1, 2, 3 or more beacons
  Colour few_beacons;           // layers hdop, error: heard by fewer than two
  Colour poor_geometry;         // layers hdop, error: HDOP above hdop_max
  Colour hatch;                 // mirror ambiguity, on every layer
  Colour wall;
  Colour closed_door;
  Colour beacon;
};
MapPalette map_palette();
// The viridis colour of a localizable point of HDOP `hdop` (layers hdop and error).
Colour hdop_colour(double hdop, double hdop_max);

// Where the fonts come from: Debian's fonts-dejavu-core.
inline constexpr const char* kDefaultFontDir = "/usr/share/fonts/truetype/dejavu";

struct MapOptions {
  Layer layer = Layer::count;
  View view = View::top;
  double px_per_m = 50.0;  // top view scale
  int width = 1280;        // 3D view size in pixels (a top view sizes itself)
  int height = 960;
  // Samples per pixel side for anti-aliasing (the picture is drawn this many times larger and
  // box-filtered down); 0 picks 3 for a top view and 2 for the 3D view.
  int supersample = 0;
  std::optional<std::size_t> room;         // top view of this room only (index into the floor plan)
  std::string title;                       // empty: "<floor plan name>: <what the layer shows>"
  std::string font_dir = kDefaultFontDir;  // DejaVuSans.ttf and DejaVuSans-Bold.ttf
  // The house's share in the subtitle counts outdoor rooms without beacons (SPEC §18).
  bool include_outdoor = false;
  // Circulation routes to draw over the floor (plan --cover routes), each a polyline in metres.
  std::vector<std::vector<geometry::Vec2>> routes;

  // Names the field and the rule on failure.
  bool IsValid(geometry::FieldError* error) const;
};

// Where a piece of text went, in output pixels [x0, x1) × [y0, y1).
struct LabelBox {
  enum class Kind { title, room, beacon, obstacle, legend };
  Kind kind = Kind::legend;
  std::string text;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  // A label that had to move away from what it names (a beacon crowded by others, a room too
  // small for its name) is tied back by a line from (x0, y0), at the thing, to (x1, y1), on
  // the box.
  struct Leader {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  };
  std::optional<Leader> leader;
};

// Where a beacon's symbol went, in output pixels: no label covers one.
struct MarkBox {
  std::string beacon;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct RenderedMap {
  // What went wrong: the options or inputs (a usage error), a font that cannot be read, or the
  // GL backend.
  enum class Failure { none, options, font, backend };
  Failure failure = Failure::none;
  std::string error;  // empty on success
  Image image;
  std::string png;           // image, encoded
  std::string sidecar_json;  // the transform (SPEC §9), see docs/render.md
  std::vector<LabelBox> labels;
  std::vector<MarkBox> marks;
  bool ok() const { return failure == Failure::none; }
};

// Keeps one GL context and the fonts across maps: creating an OSMesa context costs more than
// drawing a map. Not thread-safe; use one renderer per thread.
class MapRenderer {
 public:
  // Draws into `target`; null creates an OSMesa context on first use.
  explicit MapRenderer(std::unique_ptr<RenderTarget> target = nullptr);
  ~MapRenderer();
  MapRenderer(MapRenderer&&) noexcept;
  MapRenderer& operator=(MapRenderer&&) noexcept;

  RenderedMap render(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                     const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                     const MapOptions& options);

 private:
  friend struct RendererAccess;  // the verification pictures share the context (verify_maps.hpp)
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One map with a renderer of its own.
RenderedMap render_map(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                       const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                       const MapOptions& options);

// The largest top-view scale at most `wanted` px/m at which a map of the box `world` can be
// drawn (llvmpipe draws 16384 pixels a side, `supersample` times the picture's; 0: a top
// view's automatic 3), to 0.1 px/m; none when even 5 px/m, the least scale, is too large.
// An estimate of the picture's size with a margin to spare: a scale it returns always draws.
std::optional<double> fitting_px_per_m(const geometry::Box& world, double wanted, int supersample = 0);
// The box of all the rooms: what a house top view draws (the scene's bounds, from the plan).
geometry::Box house_box(const geometry::FloorPlan& plan);
// How the notes and refusals about a map's scale name the size of what it draws: "W x H m",
// to the metre.
std::string map_size_text(const geometry::Box& world);

// The house curve (SPEC §18): the localizable share of the planned rooms with n beacons.
struct HouseCurvePoint {
  std::size_t beacons = 0;
  double localizable_fraction = 0.0;
  double localizable_m2 = 0.0;
};
struct HouseCurveOptions {
  int width = 900;
  int height = 540;
  double target = 0.95;  // the line drawn across
  std::string title;     // empty: "Beacons against localizable floor"
  std::string font_dir = kDefaultFontDir;
  bool IsValid(geometry::FieldError* error) const;
};
// Beacons against localizable share, the last point being the plan's own, with its sidecar
// (`sappo-plot`, the points and the plot's pixel box).
RenderedMap render_house_curve(MapRenderer& renderer, std::span<const HouseCurvePoint> curve,
                               const HouseCurveOptions& options = {});

// The maps `sappo plan` writes.
struct PlanMapOptions {
  double px_per_m = 50.0;        // house maps
  double room_px_per_m = 100.0;  // one map per room
  // A top view too large to draw at its scale is drawn at the largest that fits
  // (fitting_px_per_m), and said in PlanMaps::notes; false: it fails, as an explicit scale must.
  bool fit = true;
  Layer room_layer = Layer::error;
  bool include_outdoor = false;                     // as the plan: its house share counts outdoor rooms
  std::vector<std::vector<geometry::Vec2>> routes;  // drawn on the top views (MapOptions::routes)
  std::vector<HouseCurvePoint> curve;               // a whole-house plan's curve: house_curve.png when given
  double target = 0.95;
  int width_3d = 1280;
  int height_3d = 960;
  std::string font_dir = kDefaultFontDir;
  bool IsValid(geometry::FieldError* error) const;
};

struct RenderedFile {
  std::string name;  // relative file name, e.g. "house_count.png"
  std::string bytes;
};

struct PlanMaps {
  RenderedMap::Failure failure = RenderedMap::Failure::none;
  std::string error;  // empty on success; then `files` holds every file
  std::vector<RenderedFile> files;
  // Maps drawn at a smaller scale than asked, or left out because not even 5 px/m fits
  // (a house of rooms kilometres apart: its room maps are still drawn), each with why.
  std::vector<std::string> notes;
  std::vector<std::string> left_out;  // the files of the maps left out, e.g. "house_count.png"
  bool ok() const { return failure == RenderedMap::Failure::none; }
  // (name, bytes) pairs, as the CLI's atomic writer takes them.
  std::vector<std::pair<std::string, std::string>> named_bytes() const;
  // Appends STEM.png and STEM.json; a map that failed instead clears every file, records its
  // failure (named by STEM.png) and returns false: the set is all or nothing.
  bool add(const std::string& stem, RenderedMap map);
};

// house_count.png, house_error.png, house_3d.png, house_curve.png (a curve given) and
// room_<id>.png for every room (ids with
// characters other than letters, digits, '-' and '_' have them replaced by '_'), each followed
// by its sidecar (same name, .json). Nothing is written to disk: the caller writes the files
// (atomically) where it wants them.
PlanMaps render_plan_maps(const coverage::Scene& scene, std::span<const geometry::Beacon> beacons,
                          const coverage::ExactCoverage& exact, const coverage::CoverageGrid& grid,
                          const PlanMapOptions& options = {});

}  // namespace sappo::render
