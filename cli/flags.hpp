// Command-line flags bound straight to a library's options fields: the library's defaults are
// the defaults shown, and a broken rule (Options::IsValid's FieldError) is reported with the
// flag the user typed, from the table the bindings made, never by parsing a message.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

#include "common.hpp"
#include "sappo/geometry/result.hpp"

namespace sappo::cli {

class BoundFlags {
 public:
  explicit BoundFlags(CLI::App* command) : command_(command) {}

  // `--flag` for `field` (the options struct's own name for it, as IsValid reports it).
  template <class T>
  CLI::Option* add(const std::string& flag, T& value, const std::string& field, const std::string& help) {
    CLI::Option* option = command_->add_option(flag, value, help)->capture_default_str();
    table_.emplace_back(field, option->get_name());
    return option;
  }
  template <class T>
  CLI::Option* add_flag(const std::string& flag, T& value, const std::string& field, const std::string& help) {
    CLI::Option* option = command_->add_flag(flag, value, help);
    table_.emplace_back(field, option->get_name());
    return option;
  }
  // A field set from something other than its own flag (e.g. --arcs into `arcs`).
  void name(const std::string& field, const std::string& flag) { table_.emplace_back(field, flag); }

  // The flag for a field, or the field itself when no flag sets it.
  std::string flag_of(const std::string& field) const {
    for (const auto& [f, flag] : table_) {
      if (f == field) return flag;
    }
    return field;
  }
  // Throws UsageError "--flag: rule" when `valid` is false.
  void check(bool valid, const geometry::FieldError& why) const {
    if (!valid) throw UsageError(flag_of(why.field) + ": " + why.rule);
  }

 private:
  CLI::App* command_;
  std::vector<std::pair<std::string, std::string>> table_;
};

// Checks options through a table of (field, flag) when the options were not bound by BoundFlags.
template <class Options>
void check_options(const Options& options, const BoundFlags& flags) {
  geometry::FieldError why;
  flags.check(options.IsValid(&why), why);
}

}  // namespace sappo::cli

namespace sappo::cli {

// `--model sector|beam` on every command that hears: overrides the floor plan's
// system.hearing_model (SPEC §14) for this run; empty keeps the plan's.
inline CLI::Option* add_model_flag(CLI::App* command, std::string& model) {
  return command
      ->add_option("--model", model,
                   "hearing model: sector (SPEC §3, the default) or beam (SPEC §14); overrides the "
                   "floor plan's system.hearing_model")
      ->check(CLI::IsMember({"sector", "beam"}));
}
inline void apply_model(geometry::SystemParams& system, const std::string& model) {
  // CLI::IsMember has checked the name.
  if (!model.empty()) system.hearing_model = *geometry::hearing_model_named(model);
}

}  // namespace sappo::cli
