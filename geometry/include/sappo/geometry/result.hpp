// What every library returns for input a user can get wrong: a value, or one diagnostic naming
// the file, the place in it and the rule, plus warnings either way. And what an options
// struct's IsValid reports: the field, as the struct names it, and the rule, kept apart so
// that the command line can name its own flag for the field without parsing a message.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sappo::geometry {

struct Diagnostic {
  std::string file;
  std::string path;     // JSON path such as "rooms[2].polygon", or "line 3, column 7", or a flag
  std::string message;  // the rule that was broken
  std::string str() const;
};

template <class T>
struct [[nodiscard]] Result {
  std::optional<T> value;
  std::optional<Diagnostic> error;
  std::vector<Diagnostic> warnings;
  bool ok() const { return value.has_value(); }

  static Result success(T v) {
    Result r;
    r.value = std::move(v);
    return r;
  }
  static Result failure(Diagnostic d) {
    Result r;
    r.error = std::move(d);
    return r;
  }
};

// An options struct's broken rule (Ceres's Options::IsValid, with the field kept apart).
struct FieldError {
  std::string field;  // e.g. "cell_m"; several when a rule joins them ("width, height")
  std::string rule;   // e.g. "must be in [0.001, 1] m"
  std::string str() const { return field + ": " + rule; }
};

}  // namespace sappo::geometry
