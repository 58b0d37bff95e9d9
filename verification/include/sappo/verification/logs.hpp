// Time-of-flight logs and robot paths (docs/spec.md §11), as `sappo simulate` writes them and
// `sappo verify` reads them. Reading is strict: a bad row, an unknown beacon, time going
// backwards or a non-finite value is one Diagnostic naming the file and the line.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sappo/geometry/io.hpp"
#include "sappo/geometry/plan_file.hpp"

namespace sappo::verification {

// LOG.csv: cycle,t_s,robot,beacon,tof_us,temperature_c (one row per reading).
struct LogRow {
  long long cycle = 0;
  double t_s = 0.0;
  std::string robot;
  int beacon = -1;  // index in the plan's beacons (the file holds the beacon's id)
  double tof_us = 0.0;
  double temperature_c = 20.0;
};

// PATH.csv: t_s,x,y,heading_deg (heading counter-clockwise from +x).
struct PathPoint {
  double t_s = 0.0;
  double x = 0.0;
  double y = 0.0;
  double heading_deg = 0.0;
};

inline constexpr std::string_view kLogHeader = "cycle,t_s,robot,beacon,tof_us,temperature_c";
inline constexpr std::string_view kPathHeader = "t_s,x,y,heading_deg";

// A CSV file or text read line by line (LF or CRLF, a UTF-8 BOM skipped): a buffer of a
// megabyte, never the whole file. Lines longer than kMaxLineBytes are refused.
class CsvLines {
 public:
  static constexpr std::size_t kMaxLineBytes = 65536;
  // A file: regular, at most `max_bytes` (geometry::open_input_file).
  static geometry::Result<std::unique_ptr<CsvLines>> open(const std::string& path, std::size_t max_bytes);
  // Text the caller keeps alive.
  CsvLines(std::string_view text, std::string source);
  ~CsvLines();
  CsvLines(const CsvLines&) = delete;
  CsvLines& operator=(const CsvLines&) = delete;
  // The next line (its number from 1 in *number), false at the end; throws std::runtime_error
  // with the line's number in *number when the file cannot be read or a line is too long.
  bool next(std::string_view* line, std::size_t* number);
  const std::string& source() const { return source_; }

 private:
  CsvLines(int fd, std::string source);
  bool fill();
  int fd_ = -1;
  std::string source_;
  std::string buffer_;
  std::string_view text_;  // what is left of the text (no file)
  std::size_t start_ = 0;  // in buffer_
  std::size_t number_ = 0;
  bool eof_ = false;
};

// A log read row by row (sappo verify on a log of any length): each row checked as parse_log()
// does, memory for one row and one entry per robot.
class LogReader {
 public:
  static geometry::Result<std::unique_ptr<LogReader>> open(const std::string& path, const geometry::PlanFile& plan);
  LogReader(std::unique_ptr<CsvLines> lines, const geometry::PlanFile& plan);
  ~LogReader();
  // The next row, false at the end or at the first bad one (then error() says which and why).
  bool next(LogRow* row);
  const std::optional<geometry::Diagnostic>& error() const { return error_; }
  std::size_t rows() const { return rows_; }

 private:
  struct State;
  std::unique_ptr<CsvLines> lines_;
  std::unique_ptr<State> state_;
  std::optional<geometry::Diagnostic> error_;
  std::size_t rows_ = 0;
};

// A path or truth file read row by row. As a truth (sappo verify --truth, one row per burst
// of a simulation) it may hold as many rows as a log and span any time; as a path it is
// bounded as parse_path() says.
class PathReader {
 public:
  enum class Kind { path, truth };
  static geometry::Result<std::unique_ptr<PathReader>> open(const std::string& path, Kind kind);
  PathReader(std::unique_ptr<CsvLines> lines, Kind kind);
  ~PathReader();
  bool next(PathPoint* point);
  const std::optional<geometry::Diagnostic>& error() const { return error_; }
  std::size_t rows() const { return rows_; }

 private:
  std::unique_ptr<CsvLines> lines_;
  Kind kind_;
  bool header_ = false;
  std::optional<PathPoint> first_, last_;
  std::optional<geometry::Diagnostic> error_;
  std::size_t rows_ = 0;
};

// The truth at a sequence of times that never decreases, reading the file only as far as
// needed: memory for two rows. Interpolates as path_at().
class TruthCursor {
 public:
  explicit TruthCursor(std::unique_ptr<PathReader> reader) : reader_(std::move(reader)) {}
  // False when the file holds a bad row (error() then says which) or no row at all.
  bool at(double t_s, PathPoint* out);
  // Reads the rest of the file (every row is checked), for its last time.
  bool finish();
  const std::optional<geometry::Diagnostic>& error() const { return reader_->error(); }
  std::optional<double> first_t() const { return a_ ? std::optional<double>(first_t_) : std::nullopt; }
  // Known once at() has gone past it or finish() ran.
  std::optional<double> last_t() const { return done_ && a_ ? std::optional<double>(a_->t_s) : std::nullopt; }

 private:
  bool start();
  std::unique_ptr<PathReader> reader_;
  // a_ the last row at or before the times asked so far (or the first), b_ the one after it.
  std::optional<PathPoint> a_, b_;
  double first_t_ = 0.0;
  bool started_ = false, done_ = false;
};

// One row as log_to_csv() and path_to_csv() write it, appended to *out.
void append_log_row(const LogRow& row, const geometry::PlanFile& plan, std::string* out);
void append_path_row(const PathPoint& point, std::string* out);

// Beacons are named by their plan ids; `plan` maps them to indices.
geometry::Result<std::vector<LogRow>> parse_log(std::string_view text, const std::string& source,
                                                const geometry::PlanFile& plan);
geometry::Result<std::vector<LogRow>> load_log(const std::string& path, const geometry::PlanFile& plan);
std::string log_to_csv(const std::vector<LogRow>& rows, const geometry::PlanFile& plan);

// Time strictly increasing; positions finite. (Whether a point lies in the house is the
// simulator's business: a truth path may wander.)
geometry::Result<std::vector<PathPoint>> parse_path(std::string_view text, const std::string& source);
geometry::Result<std::vector<PathPoint>> load_path(const std::string& path);
std::string path_to_csv(const std::vector<PathPoint>& path);

// The path's position and heading at time t: linear between rows (heading along the shorter
// turn), clamped at the ends.
PathPoint path_at(const std::vector<PathPoint>& path, double t_s);

}  // namespace sappo::verification
