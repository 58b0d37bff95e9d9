#include "json_reader.hpp"

#include <cmath>

#include "ring_checks.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::geometry::detail {
namespace {

using json = nlohmann::json;

std::string line_column(std::string_view text, std::size_t byte) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

// Forwards every event to nlohmann's DOM builder while tracking where it is.
class TrackingSax {
 public:
  explicit TrackingSax(json& root) : dom_(root, true) {}

  bool null() { return scalar() && dom_.null(); }
  bool boolean(bool v) { return scalar() && dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return scalar() && dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return scalar() && dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return scalar() && dom_.number_float(v, s); }
  bool string(json::string_t& v) { return scalar() && dom_.string(v); }
  bool binary(json::binary_t& v) { return scalar() && dom_.binary(v); }
  bool start_object(std::size_t n) {
    frames_.push_back({true, current_path(), {}, {}, 0});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      duplicate_ = InputError{join(f.path, k), "duplicate key '" + k + "'"};
      return false;
    }
    f.key = k;
    return dom_.key(k);
  }
  bool end_object() {
    frames_.pop_back();
    advance();
    return dom_.end_object();
  }
  bool start_array(std::size_t n) {
    frames_.push_back({false, current_path(), {}, {}, 0});
    return dom_.start_array(n);
  }
  bool end_array() {
    frames_.pop_back();
    advance();
    return dom_.end_array();
  }
  bool parse_error(std::size_t byte, const std::string& token, const nlohmann::detail::exception& ex) {
    error_byte_ = byte;
    syntax_message_ = ex.what();
    overflow_ = ex.id == 406;  // out_of_range.406: a number too large for a double
    token_ = token;
    return false;
  }

  // Path of the value about to be read.
  std::string current_path() const {
    if (frames_.empty()) return "";
    const Frame& f = frames_.back();
    return f.is_object ? join(f.path, f.key) : f.path + "[" + std::to_string(f.index) + "]";
  }

  std::optional<InputError> duplicate_;
  std::optional<std::size_t> error_byte_;
  std::string syntax_message_;
  bool overflow_ = false;
  std::string token_;

 private:
  struct Frame {
    bool is_object;
    std::string path;
    std::set<std::string> keys;
    std::string key;
    std::size_t index;
  };
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  bool scalar() {
    advance();
    return true;
  }
  void advance() {
    if (!frames_.empty() && !frames_.back().is_object) ++frames_.back().index;
  }
  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
};

// nlohmann's messages start with "[json.exception.parse_error.101] parse error at line 2,
// column 12: "; keep only the part after the position, which says what was wrong.
std::string syntax_reason(const std::string& what) {
  const auto colon = what.find(": ");
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

// Nesting deeper than the limit, or more values than the limit, found by a scan of the brackets
// and commas outside strings before any value is built: the DOM costs some 60 bytes a value,
// and the paths kept for messages would grow with the square of the depth.
void prescan(std::string_view text) {
  int depth = 0;
  std::size_t values = 1;  // each comma and each opening bracket starts one more (or a key)
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{' || c == ',') {
      if (c != ',' && ++depth > limits::kMaxJsonDepth) {
        throw InputError{line_column(text, i),
                         "nested deeper than the limit of " + std::to_string(limits::kMaxJsonDepth) + " levels"};
      }
      if (++values > limits::kMaxJsonValues) {
        throw InputError{line_column(text, i), "the document holds more than the limit of " +
                                                   std::to_string(limits::kMaxJsonValues) +
                                                   " values (numbers, strings, arrays and objects)"};
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

json parse_json_strict(std::string_view text) {
  prescan(text);
  json root;
  TrackingSax sax(root);
  bool ok = false;
  try {
    ok = json::sax_parse(text.begin(), text.end(), &sax);
  } catch (const json::out_of_range&) {
    // A number too large for a double (e.g. 1e400): the lexer refuses it before the handler.
    throw InputError{sax.current_path().empty() ? "(document)" : sax.current_path(),
                     "number is not finite (too large for a double)"};
  } catch (const json::exception& ex) {
    throw InputError{"(document)", syntax_reason(ex.what())};
  }
  if (sax.duplicate_) throw *sax.duplicate_;
  if (!ok && sax.overflow_) {
    throw InputError{sax.current_path().empty() ? "(document)" : sax.current_path(),
                     "number " + sax.token_ + " is not finite (too large for a double)"};
  }
  if (!ok) {
    const std::size_t byte = sax.error_byte_.value_or(text.size());
    // The reported byte is one past the offending token.
    throw InputError{line_column(text, byte > 0 ? byte - 1 : 0),
                     "malformed JSON: " + syntax_reason(sax.syntax_message_)};
  }
  return root;
}

void Node::fail(const std::string& message) const { throw InputError{path_, message}; }

std::string Node::child_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

void Node::expect_object(std::initializer_list<std::string_view> keys) const {
  if (!value_->is_object()) fail("must be an object");
  for (const auto& item : value_->items()) {
    bool known = false;
    for (auto k : keys) known = known || item.key() == k;
    if (!known && warnings_) {
      warnings_->push_back({*file_, child_path(item.key()), "unknown key, ignored"});
    }
  }
}

bool Node::has(std::string_view key) const { return value_->is_object() && value_->contains(key); }

Node Node::at(std::string_view key) const {
  if (!value_->is_object()) fail("must be an object");
  auto it = value_->find(key);
  if (it == value_->end()) fail("missing required key '" + std::string(key) + "'");
  return Node(*it, child_path(key), warnings_, file_);
}

std::optional<Node> Node::find(std::string_view key) const {
  if (!value_->is_object()) fail("must be an object");
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return Node(*it, child_path(key), warnings_, file_);
}

std::size_t Node::size() const {
  if (!value_->is_array()) fail("must be an array");
  return value_->size();
}

Node Node::operator[](std::size_t index) const {
  return Node((*value_)[index], path_ + "[" + std::to_string(index) + "]", warnings_, file_);
}

double Node::number() const {
  if (!value_->is_number()) fail("must be a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("must be a finite number");
  return v;
}

int Node::integer() const {
  if (!value_->is_number_integer()) fail("must be an integer");
  const auto v = value_->get<long long>();
  if (v < -1000000000LL || v > 1000000000LL) fail("integer out of range");
  return static_cast<int>(v);
}

std::string Node::string() const {
  if (!value_->is_string()) fail("must be a string");
  return value_->get<std::string>();
}

bool Node::boolean() const {
  if (!value_->is_boolean()) fail("must be true or false");
  return value_->get<bool>();
}

double Node::coordinate() const {
  const double v = number();
  if (!(std::abs(v) <= limits::kMaxCoordinate_m)) {
    fail("outside the coordinate range: x and y must be within ±" + num(limits::kMaxCoordinate_m) + " m, got " +
         general(v));
  }
  return v;
}

Vec2 Node::point() const {
  if (!value_->is_array() || value_->size() != 2) fail("must be a point [x, y]");
  return {(*this)[0].coordinate(), (*this)[1].coordinate()};
}

Ring Node::ring() const {
  const std::size_t n = size();
  if (n > limits::kMaxRingVertices) {
    fail("a polygon " +
         limits::over_limit("vertices", static_cast<double>(n), static_cast<double>(limits::kMaxRingVertices)));
  }
  Ring ring;
  ring.reserve(n);
  for (std::size_t i = 0; i < n; ++i) ring.push_back((*this)[i].point());
  // A closed ring as GeoJSON writes it repeats the first vertex; that is the same polygon.
  if (ring.size() > 3 && ring.front() == ring.back()) ring.pop_back();
  return ring;
}

Segment Node::segment() const {
  if (!value_->is_array() || value_->size() != 2) fail("must be a segment [[x, y], [x, y]]");
  Segment s{(*this)[0].point(), (*this)[1].point()};
  if (s.length() < 1e-6) fail("segment has zero length");
  return s;
}

}  // namespace sappo::geometry::detail
