// sappo: plan ultrasonic indoor positioning deployments (docs/spec.md §6).
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "sappo/geometry/limits.hpp"

int main(int argc, char** argv) {
  using namespace sappo::cli;
  CLI::App app{"sappo: plan, map, configure and verify SAPPO ultrasonic positioning deployments"};
  app.set_version_flag("--version", std::string("sappo ") + SAPPO_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  GlobalOptions global;
  app.add_flag("--quiet", global.quiet, "no progress output on stderr");
  app.add_option("--level", global.level,
                 "the level of a Sweet Home 3D home to import, by name or id (default: the level with the "
                 "most room floor area)");
  std::vector<Runner> runners;
  for (const auto& command : registered_commands()) runners.push_back(command.add(app, global));
  if (argc > 1 && argv[1][0] != '-') {
    bool known = false;
    std::string names;
    for (const CLI::App* sub : app.get_subcommands({})) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "sappo: unknown command '" << sappo::geometry::printable(argv[1]) << "' (commands: " << names
                << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "sappo: " << sappo::geometry::printable(e.what())
              << "\n(run 'sappo --help' or 'sappo COMMAND --help')\n";
    return 2;
  }
  set_global_options(global);
  try {
    for (auto& run : runners) {
      const int rc = run();
      if (rc >= 0) return rc;
    }
    return 0;
  } catch (const UsageError& e) {
    // A message may quote a name or a flag's value: one line, never a terminal escape.
    std::cerr << "sappo: " << sappo::geometry::printable(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sappo: internal error: " << e.what() << "\n";
    return 1;
  }
}
