// A strict JSON reader for our file formats (internal header).
//
// Parsing goes through nlohmann's SAX interface so that a duplicate key, which a DOM parser
// would silently collapse to its last value, is an error naming its path, and a syntax error or
// an overflowing number names its line and column. Walking the document with Node keeps the
// JSON path of every value for messages, and reports the keys nobody asked for as warnings.
#pragma once

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/io.hpp"

namespace sappo::geometry::detail {

// Thrown inside the loaders only; the loaders turn it into a Diagnostic.
struct InputError {
  std::string path;
  std::string message;
};

// Parses `text` or throws InputError with "line L, column C" or a JSON path.
nlohmann::json parse_json_strict(std::string_view text);

class Node {
 public:
  Node(const nlohmann::json& value, std::string path, std::vector<Diagnostic>* warnings, const std::string* file)
      : value_(&value), path_(std::move(path)), warnings_(warnings), file_(file) {}

  const std::string& path() const { return path_; }
  const nlohmann::json& json() const { return *value_; }
  [[noreturn]] void fail(const std::string& message) const;

  // Object access. `keys` lists every key this object may have; others become warnings.
  void expect_object(std::initializer_list<std::string_view> keys) const;
  bool has(std::string_view key) const;
  Node at(std::string_view key) const;  // required member
  std::optional<Node> find(std::string_view key) const;

  // Array access.
  std::size_t size() const;  // requires an array
  Node operator[](std::size_t index) const;

  double number() const;      // finite
  double coordinate() const;  // a finite x or y within the coordinate range (limits.hpp)
  int integer() const;
  std::string string() const;
  bool boolean() const;
  Vec2 point() const;       // [x, y]
  Ring ring() const;        // [[x, y], ...]; a repeated closing vertex is dropped
  Segment segment() const;  // [[x, y], [x, y]]

 private:
  std::string child_path(std::string_view key) const;
  const nlohmann::json* value_;
  std::string path_;
  std::vector<Diagnostic>* warnings_;
  const std::string* file_;
};

}  // namespace sappo::geometry::detail
