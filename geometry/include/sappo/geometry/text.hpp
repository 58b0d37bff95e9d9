// Numbers as text: one way each, for every file, table and message the tool writes.
#pragma once

#include <string>

namespace sappo::geometry {

// printf's "%.*f": fixed(2.5, 2) is "2.50".
std::string fixed(double v, int decimals);
// The same, but a value that rounds to zero never shows a minus ("-0.000" reads back alike, but
// looks like a sign error in a log).
std::string fixed_unsigned_zero(double v, int decimals);
// At most four decimals, trailing zeros dropped: 1.5, 0.25, 3 (messages about coordinates).
std::string compact(double v);
// C++ stream output at this many significant digits: 0.1, 1e+12.
std::string general(double v, int digits = 6);
// A share as a percentage: percent(0.968, 1) is "96.8 %".
std::string percent(double share, int decimals);

}  // namespace sappo::geometry
