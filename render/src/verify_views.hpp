// What the verification pictures share: the fixes they count and the way they write errors.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sappo/render/verify_maps.hpp"

namespace sappo::render {

// A fix the pictures count: usable, with a finite error and position.
bool counted(const TrackPoint& p);

// Errors in metres, ascending: every counted fix; those where the plan calls the true position
// localizable; the settled ones among those (the tool's "of those, settled").
struct ErrorSets {
  std::vector<double> all, localizable, settled;
};
ErrorSets error_sets(std::span<const TrackPoint> points);

// Nearest rank, as the tool's statistics (coverage::percentile): the error at or below which
// p % of the fixes lie. `sorted` ascending and not empty.
double nearest_rank(const std::vector<double>& sorted, double p);
// Share (0..1) of `sorted` at or below `limit`.
double share_within(const std::vector<double>& sorted, double limit);

// "1200 cycles", or for a sample of a longer log "1200 of the log's 9851060 cycles".
std::string cycles_text(std::size_t points, std::size_t log_cycles);

// "5.7 mm" from metres, one decimal as `sappo verify` prints.
std::string mm_text(double metres);

// Millimetres rounded to a micrometre for the sidecars.
double sidecar_mm(double metres);

}  // namespace sappo::render
