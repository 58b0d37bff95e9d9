#include "formats.hpp"

#include <fstream>
#include <sstream>

#include "ring_checks.hpp"

namespace sappo::geometry {
namespace detail {

void check_format(const Node& root, std::string_view format) {
  const std::string got = root.at("format").string();
  if (got != format) {
    root.at("format").fail("must be \"" + std::string(format) + "\", got \"" + got + "\"");
  }
  const Node version = root.at("version");
  if (!version.json().is_number_integer() || version.integer() != 1) {
    version.fail("unsupported version " + version.json().dump() + " (this tool reads version 1)");
  }
}

double positive(const Node& node) {
  const double v = node.number();
  if (!(v > 0)) node.fail("must be greater than 0, got " + num(v));
  return v;
}

}  // namespace detail

std::string Diagnostic::str() const { return file + ": " + path + ": " + message; }

std::optional<std::string> read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream os;
  os << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return os.str();
}

}  // namespace sappo::geometry
