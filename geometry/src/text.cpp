#include "sappo/geometry/text.hpp"

#include <cstdio>
#include <sstream>

namespace sappo::geometry {

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string fixed_unsigned_zero(double v, int decimals) {
  std::string s = fixed(v, decimals);
  if (s.rfind("-0", 0) == 0 && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

std::string compact(double v) {
  std::string s = fixed(v, 4);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

std::string general(double v, int digits) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

std::string percent(double share, int decimals) { return fixed(share * 100.0, decimals) + " %"; }

}  // namespace sappo::geometry
