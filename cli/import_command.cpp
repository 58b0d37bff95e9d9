// `sappo import HOME -o FLOORPLAN.json`: a Sweet Home 3D home as a floor plan (docs/spec.md §13).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "sappo/geometry/io.hpp"
#include "sappo/sweethome/home.hpp"

namespace sappo::cli {
namespace {

Runner add_import_command(CLI::App& app, const GlobalOptions& global) {
  struct Args {
    std::string home;
    std::string out;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "import",
      "Turn a Sweet Home 3D home (.sh3d, .sh3x or Home.xml) into a sappo-floorplan file: one level "
      "(--level NAME|ID; default: the level with the most room floor area), its rooms, doors, windows, "
      "furniture and outlets. Every command taking a FLOORPLAN also takes a home directly.");
  cmd->add_option("HOME", args->home, "Sweet Home 3D home: .sh3d, .sh3x or Home.xml")->required();
  cmd->add_option("-o,--output", args->out, "the floor plan to write (FLOORPLAN.json)")->required();
  return [cmd, args, &global]() -> int {
    if (!cmd->parsed()) return -1;
    OutputSet out({args->home});
    out.expect_file(args->out);
    sweethome::ImportOptions options;
    options.level = global.level;
    auto home = sweethome::import_home(args->home, options);
    for (const auto& w : home.warnings) std::cerr << "sappo: warning: " << w.str() << "\n";
    if (!home.ok()) throw UsageError(home.error->str());
    out.add(args->out, geometry::floorplan_to_json(home.value->plan));
    out.commit();
    if (!global.quiet) std::cerr << args->home << ": " << home.value->summary.text();
    std::cout << "wrote " << args->out << "\n";
    return 0;
  };
}

}  // namespace

SAPPO_REGISTER_COMMAND(5, add_import_command);

}  // namespace sappo::cli
