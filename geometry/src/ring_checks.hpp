// Exact checks on user rings, shared by the floor plan and beacon loaders (internal header).
#pragma once

#include <optional>
#include <string>

#include "sappo/geometry/types.hpp"

namespace sappo::geometry::detail {

// Why a ring (as read, without a repeated closing vertex) is not a valid simple polygon,
// naming vertices by their index in the file; nullopt when it is valid.
std::optional<std::string> ring_problem(const Ring& ring);

// Whether the whole segment lies on the ring's boundary within `tolerance` metres.
bool segment_on_ring_boundary(const Ring& ring, const Segment& segment, double tolerance);

// Short decimal text for a number, for messages (up to 4 decimals, no trailing zeros).
std::string num(double v);
std::string point_text(Vec2 p);

}  // namespace sappo::geometry::detail
