#include "sappo/verification/logs.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

namespace sappo::verification {
namespace {

using geometry::Diagnostic;
using geometry::Result;

struct LineError {
  std::size_t line;
  std::string message;
};

// Splits text into lines (LF or CRLF), numbering from 1.
std::vector<std::pair<std::size_t, std::string_view>> lines_of(std::string_view text) {
  std::vector<std::pair<std::size_t, std::string_view>> out;
  std::size_t number = 1, start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!(end == text.size() && line.empty())) out.emplace_back(number, line);
    ++number;
    start = end + 1;
  }
  return out;
}

std::vector<std::string_view> fields_of(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view f = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\t')) f.remove_prefix(1);
    while (!f.empty() && (f.back() == ' ' || f.back() == '\t')) f.remove_suffix(1);
    out.push_back(f);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

double number(std::string_view field, const char* name, std::size_t line) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size() || field.empty()) {
    throw LineError{line, std::string(name) + ": '" + std::string(field) + "' is not a number"};
  }
  if (!std::isfinite(v)) throw LineError{line, std::string(name) + ": must be finite"};
  return v;
}

// A number within ±limit, with the unit and what the limit is, for the message.
double bounded(std::string_view field, const char* name, std::size_t line, double limit, const char* unit,
               const char* what) {
  const double v = number(field, name, line);
  if (!(std::abs(v) <= limit)) {
    throw LineError{line, std::string(name) + ": must be within ±" + geometry::general(limit) + " " + unit + " (" +
                              what + "), got " + geometry::general(v)};
  }
  return v;
}

long long integer(std::string_view field, const char* name, std::size_t line) {
  long long v = 0;
  const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), v);
  if (ec != std::errc() || end != field.data() + field.size() || field.empty()) {
    throw LineError{line, std::string(name) + ": '" + std::string(field) + "' is not a whole number"};
  }
  return v;
}

template <class T, class Parse>
Result<T> parse_csv(std::string_view text, const std::string& source, std::string_view header,
                    std::size_t max_rows, Parse parse_rows) {
  Result<T> out;
  try {
    // A UTF-8 byte order mark, as some spreadsheets write it, is not part of the header.
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    // The rows are counted before any is stored: a limit, not an exhausted machine.
    const auto newlines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    if (newlines > max_rows + 1) {
      throw LineError{max_rows + 2, "the file " + geometry::limits::over_limit("rows", static_cast<double>(newlines - 1),
                                                                               static_cast<double>(max_rows))};
    }
    const auto lines = lines_of(text);
    if (lines.empty()) throw LineError{1, "empty file: expected the header '" + std::string(header) + "'"};
    if (lines[0].second != header) {
      throw LineError{1, "header must be '" + std::string(header) + "', got '" + std::string(lines[0].second) + "'"};
    }
    out.value = parse_rows(lines);
  } catch (const LineError& e) {
    out.error = Diagnostic{source, "line " + std::to_string(e.line), e.message};
    out.value.reset();
  }
  return out;
}

template <class T, class F>
Result<T> load_with(const std::string& path, F parse) {
  auto text = geometry::read_input_file(path, geometry::limits::kMaxCsvFileBytes);
  if (!text.ok()) return Result<T>::failure(*text.error);
  return parse(*text.value);
}

// A data row's fields: an empty line, or a row without the header's `count` fields, is refused.
std::vector<std::string_view> row_fields(std::size_t line, std::string_view content, std::size_t count,
                                         std::string_view header) {
  if (content.empty()) throw LineError{line, "empty line"};
  auto f = fields_of(content);
  if (f.size() != count) {
    throw LineError{line, "expected " + std::to_string(count) + " fields (" + std::string(header) + "), got " +
                              std::to_string(f.size())};
  }
  return f;
}

std::string fixed(double v, int decimals) { return geometry::fixed_unsigned_zero(v, decimals); }

constexpr double kMaxFlight_us = 1e6;

}  // namespace

Result<std::vector<LogRow>> parse_log(std::string_view text, const std::string& source,
                                      const geometry::PlanFile& plan) {
  std::map<std::string, int, std::less<>> index;
  for (std::size_t i = 0; i < plan.beacons.size(); ++i) index[plan.beacons[i].id] = static_cast<int>(i);
  return parse_csv<std::vector<LogRow>>(text, source, kLogHeader, geometry::limits::kMaxLogRows, [&](const auto& lines) {
    std::vector<LogRow> rows;
    rows.reserve(lines.size());
    // Time and cycle increase per robot (§11): robots may share a log, their rows interleaved.
    std::map<std::string, std::size_t, std::less<>> last_of_robot;  // index into rows
    std::optional<LogRow> previous;
    for (std::size_t k = 1; k < lines.size(); ++k) {
      const auto& [line, content] = lines[k];
      const auto f = row_fields(line, content, 6, kLogHeader);
      LogRow r;
      r.cycle = integer(f[0], "cycle", line);
      if (r.cycle < 0) throw LineError{line, "cycle: must be >= 0"};
      r.t_s = bounded(f[1], "t_s", line, geometry::limits::kMaxTime_s, "s", "the time range");
      r.robot = std::string(f[2]);
      if (r.robot.empty()) throw LineError{line, "robot: must not be empty"};
      if (auto problem = geometry::name_problem(r.robot); !problem.empty()) throw LineError{line, "robot: " + problem};
      const auto it = index.find(f[3]);
      if (it == index.end()) {
        throw LineError{line, "beacon: '" + std::string(f[3]) + "' is not a beacon of the plan"};
      }
      r.beacon = it->second;
      r.tof_us = number(f[4], "tof_us", line);
      // A flight of a second is 343 m: no beacon times that far (range_m is at most 100 m).
      if (!(r.tof_us > 0.0 && r.tof_us <= kMaxFlight_us)) {
        throw LineError{line, "tof_us: must be in (0, " + geometry::general(kMaxFlight_us) + "] µs, got " +
                                  geometry::general(r.tof_us)};
      }
      r.temperature_c = number(f[5], "temperature_c", line);
      if (r.temperature_c < -40.0 || r.temperature_c > 60.0) {
        throw LineError{line, "temperature_c: must be in [-40, 60] °C"};
      }
      const auto last = last_of_robot.find(r.robot);
      if (last != last_of_robot.end()) {
        const LogRow& before = rows[last->second];
        const std::string whose = " of robot '" + r.robot + "'";
        if (r.t_s < before.t_s) {
          throw LineError{line, "t_s" + whose + " goes backwards (" + fixed(r.t_s, 6) + " after " +
                                    fixed(before.t_s, 6) + ")"};
        }
        if (r.cycle < before.cycle) {
          throw LineError{line, "cycle" + whose + " goes backwards (" + std::to_string(r.cycle) + " after " +
                                    std::to_string(before.cycle) + ")"};
        }
        if (r.cycle == before.cycle && r.t_s != before.t_s) {
          throw LineError{line, "cycle " + std::to_string(r.cycle) + whose + " has two times"};
        }
        if (r.cycle != before.cycle && r.t_s == before.t_s) {
          throw LineError{line, "two cycles" + whose + " at one time"};
        }
        // A cycle is the consecutive rows of one robot: one split by another robot's rows
        // would be replayed as two bursts.
        if (r.cycle == before.cycle && previous && (previous->robot != r.robot || previous->cycle != r.cycle)) {
          throw LineError{line, "cycle " + std::to_string(r.cycle) + whose +
                                    " is split by other rows: a cycle's rows must be consecutive"};
        }
      }
      last_of_robot[r.robot] = rows.size();
      previous = r;
      rows.push_back(std::move(r));
    }
    return rows;
  });
}

Result<std::vector<LogRow>> load_log(const std::string& path, const geometry::PlanFile& plan) {
  return load_with<std::vector<LogRow>>(path, [&](const std::string& text) { return parse_log(text, path, plan); });
}

std::string log_to_csv(const std::vector<LogRow>& rows, const geometry::PlanFile& plan) {
  std::string out(kLogHeader);
  out += '\n';
  for (const auto& r : rows) {
    out += std::to_string(r.cycle) + ',' + fixed(r.t_s, 6) + ',' + r.robot + ',' +
           plan.beacons[static_cast<std::size_t>(r.beacon)].id + ',' + fixed(r.tof_us, 3) + ',' +
           fixed(r.temperature_c, 3) + '\n';
  }
  return out;
}

Result<std::vector<PathPoint>> parse_path(std::string_view text, const std::string& source) {
  using geometry::limits::kMaxCoordinate_m;
  using geometry::limits::kMaxHeading_deg;
  return parse_csv<std::vector<PathPoint>>(text, source, kPathHeader, geometry::limits::kMaxPathPoints, [&](const auto& lines) {
    std::vector<PathPoint> path;
    for (std::size_t k = 1; k < lines.size(); ++k) {
      const auto& [line, content] = lines[k];
      const auto f = row_fields(line, content, 4, kPathHeader);
      PathPoint p{bounded(f[0], "t_s", line, geometry::limits::kMaxTime_s, "s", "the time range"),
                  bounded(f[1], "x", line, kMaxCoordinate_m, "m", "the coordinate range"),
                  bounded(f[2], "y", line, kMaxCoordinate_m, "m", "the coordinate range"),
                  bounded(f[3], "heading_deg", line, kMaxHeading_deg, "°", "the heading range")};
      if (!path.empty() && !(p.t_s > path.back().t_s)) {
        throw LineError{line, "t_s must increase (" + fixed(p.t_s, 6) + " after " + fixed(path.back().t_s, 6) + ")"};
      }
      // Simulating the span costs a burst every few milliseconds: a limit, checked as read.
      if (!path.empty() && p.t_s - path.front().t_s > geometry::limits::kMaxPathSpan_s) {
        throw LineError{line, "the path spans " + geometry::general(p.t_s - path.front().t_s) +
                                  " s from its first row, more than the limit of " +
                                  geometry::general(geometry::limits::kMaxPathSpan_s) + " s"};
      }
      path.push_back(p);
    }
    if (path.empty()) throw LineError{1, "no points after the header"};
    return path;
  });
}

Result<std::vector<PathPoint>> load_path(const std::string& path) {
  return load_with<std::vector<PathPoint>>(path, [&](const std::string& text) { return parse_path(text, path); });
}

std::string path_to_csv(const std::vector<PathPoint>& path) {
  std::string out(kPathHeader);
  out += '\n';
  for (const auto& p : path) {
    out += fixed(p.t_s, 6) + ',' + fixed(p.x, 6) + ',' + fixed(p.y, 6) + ',' + fixed(p.heading_deg, 3) + '\n';
  }
  return out;
}

PathPoint path_at(const std::vector<PathPoint>& path, double t_s) {
  if (path.empty()) return {};
  if (t_s <= path.front().t_s) return path.front();
  if (t_s >= path.back().t_s) return path.back();
  const auto it = std::upper_bound(path.begin(), path.end(), t_s,
                                   [](double t, const PathPoint& p) { return t < p.t_s; });
  const PathPoint& b = *it;
  const PathPoint& a = *(it - 1);
  const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
  double turn = std::remainder(b.heading_deg - a.heading_deg, 360.0);
  return {t_s, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.heading_deg + f * turn};
}

}  // namespace sappo::verification
