// `sappo render`: one coverage map (SPEC §9) as FILE.png with its sidecar FILE.json.
#include <filesystem>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "commands.hpp"
#include "sappo/geometry/region.hpp"
#include "flags.hpp"
#include "sappo/geometry/text.hpp"
#include "sappo/coverage/coverage.hpp"
#include "sappo/render/maps.hpp"

namespace sappo::cli {

namespace {

Runner add_render_command(CLI::App& app, const GlobalOptions& global) {
  struct Args {
    std::string model;  // --model: empty keeps the floor plan's
    std::string floorplan;
    std::string beacons;
    std::string output;
    std::string layer = "count";
    std::string view = "top";
    render::MapOptions options;
    coverage::CoverageOptions coverage;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("render",
                         "Draw a coverage map: the floor coloured by the beacons that hear the robot (count), by "
                         "HDOP or by the expected error, with walls, doors, furniture, beacons, labels, legend and "
                         "scale; or the house in 3D. Writes FILE.png and FILE.json (the world-to-pixel transform). "
                         "Without FLOORPLAN: the built-in example house with its example beacons.");
  cmd->add_option("FLOORPLAN", args->floorplan, "sappo-floorplan v1 JSON file");
  cmd->add_option("--beacons", args->beacons, "sappo-beacons v1 JSON file");
  cmd->add_option("-o,--output", args->output, "the PNG to write (FILE.png; FILE.json goes beside it)")->required();
  CLI::Option* layer = cmd->add_option("--layer", args->layer, "count, hdop or error")->capture_default_str();
  cmd->add_option("--view", args->view, "top (a plan) or 3d")->capture_default_str();
  auto flags = std::make_shared<BoundFlags>(cmd);
  CLI::Option* scale = flags->add("--px-per-m", args->options.px_per_m, "px_per_m", "top view scale, pixels per metre");
  CLI::Option* width = flags->add("--width", args->options.width, "width", "3D view width, pixels");
  CLI::Option* height = flags->add("--height", args->options.height, "height", "3D view height, pixels");
  flags->name("width, height", "--width, --height");
  flags->add("--cell", args->coverage.cell_m, "cell_m", "grid cell for HDOP, ambiguity and error, metres");
  flags->add("--font-dir", args->options.font_dir, "font_dir", "directory with DejaVuSans.ttf and DejaVuSans-Bold.ttf");
  add_model_flag(cmd, args->model);
  return [cmd, args, flags, layer, scale, width, height, &global]() -> int {
    if (!cmd->parsed()) return -1;
    // Every flag and the output path are checked before any work, so that a mistake costs
    // nothing and leaves nothing behind.
    render::MapOptions options = args->options;
    const auto parsed_layer = render::parse_layer(args->layer);
    if (!parsed_layer) throw UsageError("--layer: '" + args->layer + "' is not one of count, hdop, error");
    const auto parsed_view = render::parse_view(args->view);
    if (!parsed_view) throw UsageError("--view: '" + args->view + "' is not one of top, 3d");
    options.layer = *parsed_layer;
    options.view = *parsed_view;
    if (options.view == render::View::perspective) {
      if (layer->count() > 0 && options.layer != render::Layer::count) {
        throw UsageError("--layer: the 3D view shows the count layer only");
      }
      if (scale->count() > 0)
        throw UsageError("--px-per-m: applies to --view top; the 3D view takes --width and --height");
    } else if (width->count() > 0 || height->count() > 0) {
      throw UsageError("--width, --height: apply to --view 3d; a top view is sized by --px-per-m");
    }
    check_options(options, *flags);
    const coverage::CoverageOptions& coverage_options = args->coverage;
    check_options(coverage_options, *flags);

    namespace fs = std::filesystem;
    const fs::path png(args->output);
    if (png.extension() != ".png" || png.stem().empty()) {
      throw UsageError(args->output + ": the output must be a FILE.png");
    }
    const fs::path dir = png.has_parent_path() ? png.parent_path() : fs::path(".");
    if (!fs::is_directory(dir)) throw UsageError(args->output + ": directory " + dir.string() + " does not exist");
    if (fs::is_directory(png)) throw UsageError(args->output + ": is a directory");
    fs::path sidecar = png;
    sidecar.replace_extension(".json");
    // `sappo render house.json ... -o house.png` must replace neither the floor plan by the
    // sidecar nor, with -o fp.png, a floor plan or beacon file called so.
    OutputSet out({args->floorplan, args->beacons});
    out.expect_file(png.string()).expect_file(sidecar.string());

    auto [plan, beacons] = load_house_and_beacons("render", args->floorplan, args->beacons);
    apply_model(plan.system, args->model);
    if (options.view == render::View::top) {
      // The scale the user set is kept, or refused now; the default shrinks to what fits.
      const geometry::Box world = render::house_box(plan);
      const auto fits = render::fitting_px_per_m(world, options.px_per_m, options.supersample);
      const std::string size = render::map_size_text(world);
      if (!fits) {
        throw UsageError(args->floorplan + ": the house (" + size +
                         ") does not fit in a top view even at 5 px/m; "
                         "the 3D view (--view 3d) draws it at any size");
      }
      if (*fits < options.px_per_m) {
        if (scale->count() > 0) {
          throw UsageError("--px-per-m " + geometry::general(options.px_per_m) + ": the house (" + size +
                           ") does not fit in a picture at that scale; at most " + geometry::fixed(*fits, 1) +
                           " px/m fits it");
        }
        std::cerr << "sappo: note: drawn at " << geometry::fixed(*fits, 1) << " px/m instead of "
                  << geometry::general(options.px_per_m) << ", the largest scale at which the house (" << size
                  << ") fits\n";
        options.px_per_m = *fits;
      }
    }
    check_grid_cells(plan, args->coverage.cell_m,
                     flags->flag_of("cell_m") + " " + geometry::general(args->coverage.cell_m));
    Progress progress(global, "render");
    progress.update(0.0, "coverage");
    const coverage::Scene scene(std::move(plan));
    const auto exact = coverage::exact_coverage(scene, beacons);
    progress.update(0.4, "grid");
    const auto grid = coverage::coverage_grid(scene, beacons, exact.beacon_regions, coverage_options.cell_m);
    progress.update(0.8, "drawing");
    const auto map = render::render_map(scene, beacons, exact, grid, options);
    progress.done();
    if (!map.ok()) {
      if (map.failure == render::RenderedMap::Failure::backend) throw std::runtime_error(map.error);
      throw UsageError(map.error);
    }
    out.add(png.string(), map.png);
    out.add(sidecar.string(), map.sidecar_json);
    out.commit();
    std::cout << png.string() << ": " << map.image.width << " x " << map.image.height << " pixels";
    if (options.view == render::View::top) std::cout << ", " << options.px_per_m << " px/m";
    std::cout << "; transform in " << sidecar.string() << "\n";
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(30, add_render_command);

}  // namespace sappo::cli
