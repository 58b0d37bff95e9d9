// `sappo export PLAN --into HOME -o PLANNED.sh3d`: the plan's beacons as furniture in a copy of
// the home, to walk through in Sweet Home 3D's 3D view (docs/spec.md §13).
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sappo/sweethome/home.hpp"

namespace sappo::cli {
namespace {

Runner add_export_command(CLI::App& app, const GlobalOptions& global) {
  struct Args {
    std::string plan;
    std::string home;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("export",
                         "Put a plan's beacons into a copy of the Sweet Home 3D home it was made from: one small box "
                         "per beacon (\"B3 sappo beacon\") at its place and height, turned to face its arc, with a "
                         "label. Everything else in the home is kept. The copy is a .sh3d that every command reads "
                         "back (its beacons too).");
  cmd->add_option("PLAN", args->plan, "sappo-plan v1 file (plan.json)")->required();
  cmd->add_option("--into", args->home, "the Sweet Home 3D home the plan was made from")->required();
  cmd->add_option("-o,--output", args->out, "the home to write (PLANNED.sh3d)")->required();
  return [cmd, args, &global]() -> int {
    if (!cmd->parsed()) return -1;
    namespace fs = std::filesystem;
    if (fs::path(args->out).extension() != ".sh3d") throw UsageError(args->out + ": the output must be a FILE.sh3d");
    OutputSet out({args->plan, args->home});
    out.expect_file(args->out);
    const geometry::PlanFile plan = load_plan_file(args->plan);
    sweethome::ImportOptions options;
    options.level = global.level;
    // libzip writes the new home straight into the staged file: the entries it copies from
    // the home (models, textures) never pass through memory.
    OutputSet::Stream& staged = out.stream(args->out);
    auto written = sweethome::export_home(args->home, plan, options, staged.writer_path());
    if (!written.ok()) throw UsageError(written.error->str());
    out.commit();
    std::cout << "wrote " << args->out << ": " << plan.beacons.size() << " beacons added to " << args->home << "\n";
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(25, add_export_command);

}  // namespace sappo::cli
