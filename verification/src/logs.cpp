#include "sappo/verification/logs.hpp"
#include "sappo/geometry/limits.hpp"
#include "sappo/geometry/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <stdexcept>
#include <limits>
#include <cerrno>
#include <cstring>
#include <unistd.h>

namespace sappo::verification {
namespace {

using geometry::Diagnostic;
using geometry::Result;

struct LineError {
  std::size_t line;
  std::string message;
};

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
constexpr double kMinFlight_us = 0.001;  // 1 ns: append_log_row writes three decimals

// A CsvLines failure: the reason, at a line.
struct ReadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace

// ---- CsvLines

CsvLines::CsvLines(std::string_view text, std::string source) : source_(std::move(source)), text_(text) {}
CsvLines::CsvLines(int fd, std::string source) : fd_(fd), source_(std::move(source)) {}
CsvLines::~CsvLines() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::unique_ptr<CsvLines>> CsvLines::open(const std::string& path, std::size_t max_bytes) {
  auto fd = geometry::open_input_file(path, max_bytes);
  if (!fd.ok()) return Result<std::unique_ptr<CsvLines>>::failure(*fd.error);
  return Result<std::unique_ptr<CsvLines>>::success(std::unique_ptr<CsvLines>(new CsvLines(*fd.value, path)));
}

bool CsvLines::fill() {
  if (eof_ || fd_ < 0) return false;
  buffer_.erase(0, start_);
  start_ = 0;
  constexpr std::size_t kChunk = 1u << 20;
  const std::size_t had = buffer_.size();
  buffer_.resize(had + kChunk);
  while (true) {
    const ssize_t n = ::read(fd_, buffer_.data() + had, kChunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      buffer_.resize(had);
      throw ReadError(std::string("cannot be read (") + std::strerror(errno) + ")");
    }
    buffer_.resize(had + static_cast<std::size_t>(n));
    if (n == 0) eof_ = true;
    return n > 0;
  }
}

bool CsvLines::next(std::string_view* line, std::size_t* number) {
  *number = number_ + 1;
  std::string_view out;
  if (fd_ < 0) {
    if (text_.empty()) return false;
    const std::size_t end = text_.find('\n');
    out = text_.substr(0, end);
    text_.remove_prefix(end == std::string_view::npos ? text_.size() : end + 1);
  } else {
    std::size_t end;
    while ((end = buffer_.find('\n', start_)) == std::string::npos) {
      if (buffer_.size() - start_ > kMaxLineBytes) break;
      if (!fill()) break;
    }
    if (end == std::string::npos && buffer_.size() - start_ > kMaxLineBytes) {
      throw ReadError("line longer than " + std::to_string(kMaxLineBytes) + " bytes: not a CSV row");
    }
    if (end == std::string::npos) {
      if (start_ >= buffer_.size()) return false;  // the end: the last line had its newline
      end = buffer_.size();
    }
    out = std::string_view(buffer_).substr(start_, end - start_);
    start_ = std::min(end + 1, buffer_.size());
  }
  if (out.size() > kMaxLineBytes)
    throw ReadError("line longer than " + std::to_string(kMaxLineBytes) + " bytes: not a CSV row");
  ++number_;
  // A UTF-8 byte order mark, as some spreadsheets write it, is not part of the header.
  if (number_ == 1 && out.substr(0, 3) == "\xEF\xBB\xBF") out.remove_prefix(3);
  if (!out.empty() && out.back() == '\r') out.remove_suffix(1);
  *line = out;
  return true;
}

namespace {

// The header line, or a LineError: an empty file, or another header.
void check_header(CsvLines& lines, std::string_view header) {
  std::string_view line;
  std::size_t number = 0;
  if (!lines.next(&line, &number)) throw LineError{1, "empty file: expected the header '" + std::string(header) + "'"};
  if (line != header)
    throw LineError{1, "header must be '" + std::string(header) + "', got '" + std::string(line) + "'"};
}

// The next data line: false at the end; a row past `max_rows` is refused (the work a file
// asks for is bounded as it is read).
bool data_line(CsvLines& lines, std::size_t rows_so_far, std::size_t max_rows, std::string_view* line,
               std::size_t* number) {
  try {
    if (!lines.next(line, number)) return false;
  } catch (const ReadError& e) {
    throw LineError{*number, e.what()};
  }
  if (rows_so_far >= max_rows) {
    throw LineError{*number,
                    "the file has more rows than the limit of " + geometry::general(static_cast<double>(max_rows), 12)};
  }
  return true;
}

}  // namespace

// ---- LogReader

struct LogReader::State {
  const geometry::PlanFile* plan;
  std::map<std::string, int, std::less<>> index;
  struct Last {
    long long cycle;
    double t_s;
  };
  // Time and cycle increase per robot (§11): robots may share a log, their rows interleaved.
  std::map<std::string, Last, std::less<>> last_of_robot;
  bool header = false;
  bool has_previous = false;
  std::string previous_robot;
  long long previous_cycle = 0;
};

LogReader::LogReader(std::unique_ptr<CsvLines> lines, const geometry::PlanFile& plan)
    : lines_(std::move(lines)), state_(std::make_unique<State>()) {
  state_->plan = &plan;
  for (std::size_t i = 0; i < plan.beacons.size(); ++i) state_->index[plan.beacons[i].id] = static_cast<int>(i);
}
LogReader::~LogReader() = default;

Result<std::unique_ptr<LogReader>> LogReader::open(const std::string& path, const geometry::PlanFile& plan) {
  auto lines = CsvLines::open(path, geometry::limits::kMaxLogFileBytes);
  if (!lines.ok()) return Result<std::unique_ptr<LogReader>>::failure(*lines.error);
  return Result<std::unique_ptr<LogReader>>::success(std::make_unique<LogReader>(std::move(*lines.value), plan));
}

bool LogReader::next(LogRow* out) {
  if (error_) return false;
  State& st = *state_;
  std::size_t line = 1;
  try {
    if (!st.header) {
      check_header(*lines_, kLogHeader);
      st.header = true;
    }
    std::string_view content;
    if (!data_line(*lines_, rows_, geometry::limits::kMaxLogRows, &content, &line)) return false;
    const auto f = row_fields(line, content, 6, kLogHeader);
    LogRow r;
    r.cycle = integer(f[0], "cycle", line);
    if (r.cycle < 0) throw LineError{line, "cycle: must be >= 0"};
    r.t_s = bounded(f[1], "t_s", line, geometry::limits::kMaxTime_s, "s", "the time range");
    r.robot = std::string(f[2]);
    if (r.robot.empty()) throw LineError{line, "robot: must not be empty"};
    if (auto problem = geometry::name_problem(r.robot); !problem.empty()) throw LineError{line, "robot: " + problem};
    const auto it = st.index.find(f[3]);
    if (it == st.index.end()) {
      throw LineError{line, "beacon: '" + std::string(f[3]) + "' is not a beacon of the plan"};
    }
    r.beacon = it->second;
    r.tof_us = number(f[4], "tof_us", line);
    // A flight of a second is 343 m: no beacon times that far (range_m is at most 100 m).
    // From a nanosecond, the resolution the tool writes flights to: a smaller one would be
    // written as 0 and refused when read back (found by fuzz_log).
    if (!(r.tof_us >= kMinFlight_us && r.tof_us <= kMaxFlight_us)) {
      throw LineError{line, "tof_us: must be in [" + geometry::general(kMinFlight_us) + ", " +
                                geometry::general(kMaxFlight_us) + "] µs, got " + geometry::general(r.tof_us)};
    }
    r.temperature_c = number(f[5], "temperature_c", line);
    if (r.temperature_c < -40.0 || r.temperature_c > 60.0) {
      throw LineError{line, "temperature_c: must be in [-40, 60] °C"};
    }
    auto last = st.last_of_robot.find(r.robot);
    if (last != st.last_of_robot.end()) {
      const State::Last& before = last->second;
      const std::string whose = " of robot '" + r.robot + "'";
      if (r.t_s < before.t_s) {
        throw LineError{line,
                        "t_s" + whose + " goes backwards (" + fixed(r.t_s, 6) + " after " + fixed(before.t_s, 6) + ")"};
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
      if (r.cycle == before.cycle && st.has_previous &&
          (st.previous_robot != r.robot || st.previous_cycle != r.cycle)) {
        throw LineError{line, "cycle " + std::to_string(r.cycle) + whose +
                                  " is split by other rows: a cycle's rows must be consecutive"};
      }
      last->second = {r.cycle, r.t_s};
    } else {
      // Each robot is replayed by a core of its own: their number is bounded, not the rows'.
      if (st.last_of_robot.size() >= geometry::limits::kMaxLogRobots) {
        throw LineError{line, "robot: the log names more robots than the limit of " +
                                  std::to_string(geometry::limits::kMaxLogRobots)};
      }
      st.last_of_robot.emplace(r.robot, State::Last{r.cycle, r.t_s});
    }
    st.has_previous = true;
    st.previous_robot = r.robot;
    st.previous_cycle = r.cycle;
    ++rows_;
    *out = std::move(r);
    return true;
  } catch (const LineError& e) {
    error_ = Diagnostic{lines_->source(), "line " + std::to_string(e.line), e.message};
    return false;
  }
}

Result<std::vector<LogRow>> parse_log(std::string_view text, const std::string& source,
                                      const geometry::PlanFile& plan) {
  LogReader reader(std::make_unique<CsvLines>(text, source), plan);
  std::vector<LogRow> rows;
  LogRow row;
  while (reader.next(&row)) rows.push_back(std::move(row));
  if (reader.error()) return Result<std::vector<LogRow>>::failure(*reader.error());
  return Result<std::vector<LogRow>>::success(std::move(rows));
}

Result<std::vector<LogRow>> load_log(const std::string& path, const geometry::PlanFile& plan) {
  auto reader = LogReader::open(path, plan);
  if (!reader.ok()) return Result<std::vector<LogRow>>::failure(*reader.error);
  std::vector<LogRow> rows;
  LogRow row;
  while ((*reader.value)->next(&row)) rows.push_back(std::move(row));
  if ((*reader.value)->error()) return Result<std::vector<LogRow>>::failure(*(*reader.value)->error());
  return Result<std::vector<LogRow>>::success(std::move(rows));
}

void append_log_row(const LogRow& r, const geometry::PlanFile& plan, std::string* out) {
  char buf[96];
  const int n = std::snprintf(buf, sizeof buf, "%lld,", r.cycle);
  out->append(buf, static_cast<std::size_t>(n));
  *out += fixed(r.t_s, 6);
  *out += ',';
  *out += r.robot;
  *out += ',';
  *out += plan.beacons[static_cast<std::size_t>(r.beacon)].id;
  *out += ',';
  *out += fixed(r.tof_us, 3);
  *out += ',';
  *out += fixed(r.temperature_c, 3);
  *out += '\n';
}

std::string log_to_csv(const std::vector<LogRow>& rows, const geometry::PlanFile& plan) {
  std::string out(kLogHeader);
  out += '\n';
  for (const auto& r : rows) append_log_row(r, plan, &out);
  return out;
}

// ---- PathReader

PathReader::PathReader(std::unique_ptr<CsvLines> lines, Kind kind) : lines_(std::move(lines)), kind_(kind) {}
PathReader::~PathReader() = default;

Result<std::unique_ptr<PathReader>> PathReader::open(const std::string& path, Kind kind) {
  auto lines = CsvLines::open(
      path, kind == Kind::truth ? geometry::limits::kMaxLogFileBytes : geometry::limits::kMaxCsvFileBytes);
  if (!lines.ok()) return Result<std::unique_ptr<PathReader>>::failure(*lines.error);
  return Result<std::unique_ptr<PathReader>>::success(std::make_unique<PathReader>(std::move(*lines.value), kind));
}

bool PathReader::next(PathPoint* out) {
  using geometry::limits::kMaxCoordinate_m;
  using geometry::limits::kMaxHeading_deg;
  if (error_) return false;
  std::size_t line = 1;
  try {
    if (!header_) {
      check_header(*lines_, kPathHeader);
      header_ = true;
    }
    std::string_view content;
    const std::size_t max_rows =
        kind_ == Kind::truth ? geometry::limits::kMaxLogRows : geometry::limits::kMaxPathPoints;
    if (!data_line(*lines_, rows_, max_rows, &content, &line)) {
      if (rows_ == 0) throw LineError{1, "no points after the header"};
      return false;
    }
    const auto f = row_fields(line, content, 4, kPathHeader);
    PathPoint p{bounded(f[0], "t_s", line, geometry::limits::kMaxTime_s, "s", "the time range"),
                bounded(f[1], "x", line, kMaxCoordinate_m, "m", "the coordinate range"),
                bounded(f[2], "y", line, kMaxCoordinate_m, "m", "the coordinate range"),
                bounded(f[3], "heading_deg", line, kMaxHeading_deg, "°", "the heading range")};
    // By a microsecond at least: the tool writes times to the microsecond (a truth file), and
    // two rows closer than that would be written as one time and refused when read back.
    if (last_ && !(std::llround(p.t_s * 1e6) > std::llround(last_->t_s * 1e6))) {
      throw LineError{line, "t_s must increase by at least 0.000001 s, the resolution the tool writes times to (" +
                                geometry::general(p.t_s) + " after " + geometry::general(last_->t_s) + ")"};
    }
    // Simulating the span costs a burst every few milliseconds: a limit, checked as read.
    // (A truth is what a simulation made, burst by burst: its length is the log's.)
    if (kind_ == Kind::path && first_ && p.t_s - first_->t_s > geometry::limits::kMaxPathSpan_s) {
      throw LineError{line, "the path spans " + geometry::general(p.t_s - first_->t_s) +
                                " s from its first row, more than the limit of " +
                                geometry::general(geometry::limits::kMaxPathSpan_s) + " s"};
    }
    if (!first_) first_ = p;
    last_ = p;
    ++rows_;
    *out = p;
    return true;
  } catch (const LineError& e) {
    error_ = Diagnostic{lines_->source(), "line " + std::to_string(e.line), e.message};
    return false;
  }
}

namespace {
Result<std::vector<PathPoint>> read_path(PathReader& reader) {
  std::vector<PathPoint> path;
  PathPoint p;
  while (reader.next(&p)) path.push_back(p);
  if (reader.error()) return Result<std::vector<PathPoint>>::failure(*reader.error());
  return Result<std::vector<PathPoint>>::success(std::move(path));
}
}  // namespace

Result<std::vector<PathPoint>> parse_path(std::string_view text, const std::string& source) {
  PathReader reader(std::make_unique<CsvLines>(text, source), PathReader::Kind::path);
  return read_path(reader);
}

Result<std::vector<PathPoint>> load_path(const std::string& path) {
  auto reader = PathReader::open(path, PathReader::Kind::path);
  if (!reader.ok()) return Result<std::vector<PathPoint>>::failure(*reader.error);
  return read_path(**reader.value);
}

void append_path_row(const PathPoint& p, std::string* out) {
  *out += fixed(p.t_s, 6);
  *out += ',';
  *out += fixed(p.x, 6);
  *out += ',';
  *out += fixed(p.y, 6);
  *out += ',';
  *out += fixed(p.heading_deg, 3);
  *out += '\n';
}

std::string path_to_csv(const std::vector<PathPoint>& path) {
  std::string out(kPathHeader);
  out += '\n';
  for (const auto& p : path) append_path_row(p, &out);
  return out;
}

// ---- TruthCursor

bool TruthCursor::start() {
  if (started_) return a_.has_value();
  started_ = true;
  PathPoint p;
  if (!reader_->next(&p)) return false;
  a_ = p;
  first_t_ = p.t_s;
  if (reader_->next(&p)) {
    b_ = p;
  } else {
    done_ = !reader_->error();
  }
  return !reader_->error();
}

bool TruthCursor::at(double t_s, PathPoint* out) {
  if (!start()) return false;
  while (b_ && b_->t_s <= t_s) {
    a_ = b_;
    PathPoint p;
    if (reader_->next(&p)) {
      b_ = p;
    } else {
      if (reader_->error()) return false;
      b_.reset();
      done_ = true;
    }
  }
  if (t_s <= a_->t_s || !b_) {
    *out = *a_;
    return true;
  }
  const double f = (t_s - a_->t_s) / (b_->t_s - a_->t_s);
  const double turn = std::remainder(b_->heading_deg - a_->heading_deg, 360.0);
  *out = {t_s, a_->x + f * (b_->x - a_->x), a_->y + f * (b_->y - a_->y), a_->heading_deg + f * turn};
  return true;
}

bool TruthCursor::finish() {
  PathPoint ignored;
  return at(std::numeric_limits<double>::infinity(), &ignored);
}

PathPoint path_at(const std::vector<PathPoint>& path, double t_s) {
  if (path.empty()) return {};
  if (t_s <= path.front().t_s) return path.front();
  if (t_s >= path.back().t_s) return path.back();
  const auto it =
      std::upper_bound(path.begin(), path.end(), t_s, [](double t, const PathPoint& p) { return t < p.t_s; });
  const PathPoint& b = *it;
  const PathPoint& a = *(it - 1);
  const double f = (t_s - a.t_s) / (b.t_s - a.t_s);
  double turn = std::remainder(b.heading_deg - a.heading_deg, 360.0);
  return {t_s, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.heading_deg + f * turn};
}

}  // namespace sappo::verification
