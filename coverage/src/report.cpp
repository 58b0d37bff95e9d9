#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>

#include "sappo/coverage/coverage.hpp"
#include "sappo/geometry/text.hpp"

namespace sappo::coverage {
namespace {

using ordered_json = nlohmann::ordered_json;

// Reports carry what a reader can use, not binary noise: micrometre-square areas, 1e-6
// fractions, 1e-4 HDOP. The library structures keep full precision.
// Dividing by a power of ten (not multiplying by its inverse) gives the double nearest the
// decimal, which the JSON writer then prints in its shortest form.
double round_to(double v, double unit) {
  const double scale = std::round(1.0 / unit);
  return std::round(v * scale) / scale;
}

ordered_json levels_json(const std::array<double, 3>& covered) {
  ordered_json j;
  for (std::size_t k = 0; k < 3; ++k) j[std::to_string(k + 1)] = round_to(covered[k], 1e-6);
  return j;
}

ordered_json spread_json(const Percentiles& p, double unit, bool with_max) {
  if (!p.valid) return nullptr;
  ordered_json j;
  j["p50"] = round_to(p.p50, unit);
  j["p95"] = round_to(p.p95, unit);
  if (with_max) j["max"] = round_to(p.max, unit);
  return j;
}

using geometry::fixed;

}  // namespace

std::string to_json(const CoverageReport& report) {
  ordered_json doc;
  doc["name"] = report.name;
  doc["beacons"] = report.beacons;
  doc["hearing_model"] = std::string(geometry::to_string(report.hearing_model));
  doc["cell_m"] = report.cell_m;
  doc["rooms"] = ordered_json::array();
  for (const auto& r : report.rooms) {
    ordered_json j;
    j["id"] = r.id;
    j["name"] = r.name;
    j["area_m2"] = round_to(r.area_m2, 1e-6);
    j["navigable_m2"] = round_to(r.navigable_m2, 1e-6);
    j["covered_m2"] = levels_json(r.covered_m2);
    j["ambiguous_m2"] = round_to(r.ambiguous_m2, 1e-6);
    j["localizable_m2"] = round_to(r.localizable_m2, 1e-6);
    j["localizable_fraction"] = round_to(r.localizable_fraction, 1e-6);
    j["hdop"] = spread_json(r.hdop, 1e-4, true);
    j["expected_error_m"] = spread_json(r.expected_error_m, 1e-6, true);
    if (!report.corridors.empty()) {
      const auto& c = report.corridors[doc["rooms"].size()];
      j["corridor"] = {{"area_m2", round_to(c.area_m2, 1e-6)},
                       {"localizable_m2", round_to(c.localizable_m2, 1e-6)},
                       {"localizable_fraction", round_to(c.localizable_fraction, 1e-6)}};
    }
    doc["rooms"].push_back(std::move(j));
  }
  const HouseCoverage& h = report.house;
  ordered_json house;
  house["area_m2"] = round_to(h.area_m2, 1e-6);
  house["navigable_m2"] = round_to(h.navigable_m2, 1e-6);
  house["covered_m2"] = levels_json(h.covered_m2);
  house["ambiguous_m2"] = round_to(h.ambiguous_m2, 1e-6);
  house["localizable_m2"] = round_to(h.localizable_m2, 1e-6);
  house["localizable_fraction"] = round_to(h.localizable_fraction, 1e-6);
  house["left_out"] = report.left_out;
  if (!report.corridors.empty()) {
    const auto& c = report.house_corridor;
    house["corridor"] = {{"area_m2", round_to(c.area_m2, 1e-6)},
                         {"localizable_m2", round_to(c.localizable_m2, 1e-6)},
                         {"localizable_fraction", round_to(c.localizable_fraction, 1e-6)}};
  }
  doc["house"] = std::move(house);
  return doc.dump(2) + "\n";
}

std::string to_text(const CoverageReport& report) {
  std::ostringstream os;
  os << "Coverage of \"" << report.name << "\" by " << report.beacons << " beacon" << (report.beacons == 1 ? "" : "s")
     << ", " << geometry::to_string(report.hearing_model)
     << " model (areas exact; HDOP, ambiguity and localizable on a " << fixed(report.cell_m * 100.0, 1)
     << " cm grid)\n\n";
  const std::vector<std::pair<std::string, std::size_t>> columns = {
      {"room", 14},  {"area m²", 9},    {"navig. m²", 10},   {"k≥1 m²", 9},        {"k≥2 m²", 9},
      {"k≥3 m²", 9}, {"ambig. m²", 10}, {"localizable", 18}, {"HDOP p50/p95", 14}, {"error p50/p95 mm", 18}};
  auto width_of = [](const std::string& s) {
    // Display width: count UTF-8 code points, not bytes.
    std::size_t n = 0;
    for (unsigned char c : s) n += (c & 0xC0) != 0x80;
    return n;
  };
  auto cell = [&](const std::string& s, std::size_t width, bool left) {
    const std::size_t w = width_of(s);
    const std::string fill(w < width ? width - w : 0, ' ');
    return left ? s + fill : fill + s;
  };
  for (std::size_t c = 0; c < columns.size(); ++c) {
    os << (c ? "  " : "") << cell(columns[c].first, columns[c].second, c == 0);
  }
  os << "\n";
  auto row = [&](const std::string& name, double area, double nav, const std::array<double, 3>& k, double amb,
                 double loc_m2, double frac, const Percentiles* hdop, const Percentiles* err) {
    std::vector<std::string> v = {
        name,
        fixed(area, 2),
        fixed(nav, 2),
        fixed(k[0], 2),
        fixed(k[1], 2),
        fixed(k[2], 2),
        fixed(amb, 2),
        fixed(loc_m2, 2) + " (" + fixed(frac * 100.0, 1) + "%)",
        hdop && hdop->valid ? fixed(hdop->p50, 2) + "/" + fixed(hdop->p95, 2) : "-",
        err && err->valid ? fixed(err->p50 * 1000.0, 1) + "/" + fixed(err->p95 * 1000.0, 1) : "-"};
    for (std::size_t c = 0; c < v.size(); ++c) {
      os << (c ? "  " : "") << cell(v[c], columns[c].second, c == 0);
    }
    os << "\n";
  };
  for (const auto& r : report.rooms) {
    row(r.id, r.area_m2, r.navigable_m2, r.covered_m2, r.ambiguous_m2, r.localizable_m2, r.localizable_fraction,
        &r.hdop, &r.expected_error_m);
  }
  const HouseCoverage& h = report.house;
  row("house", h.area_m2, h.navigable_m2, h.covered_m2, h.ambiguous_m2, h.localizable_m2, h.localizable_fraction,
      nullptr, nullptr);
  if (!report.left_out.empty()) {
    os << "\nhouse: the rooms counted; left out, outdoor without a beacon of their own:";
    for (const auto& id : report.left_out) os << " " << id;
    os << " (with them: " << fixed(report.every_room.localizable_m2, 2) << " of "
       << fixed(report.every_room.navigable_m2, 2) << " m², "
       << fixed(report.every_room.localizable_fraction * 100.0, 1) << "%).\n";
  }
  if (!report.corridors.empty()) {
    os << "\ncirculation corridors (--cover routes; each room's routes swept "
       << "by route_half_width_m):\n";
    os << cell("room", 14, true) << "  " << cell("corridor m²", 12, false) << "  " << cell("localizable", 18, false)
       << "\n";
    for (std::size_t r = 0; r < report.rooms.size(); ++r) {
      const auto& c = report.corridors[r];
      os << cell(report.rooms[r].id, 14, true) << "  " << cell(fixed(c.area_m2, 2), 12, false) << "  "
         << cell(c.area_m2 > 0 ? fixed(c.localizable_m2, 2) + " (" + fixed(c.localizable_fraction * 100.0, 1) + "%)"
                               : "-",
                 18, false)
         << "\n";
    }
    const auto& corridor = report.house_corridor;
    os << cell("house", 14, true) << "  " << cell(fixed(corridor.area_m2, 2), 12, false) << "  "
       << cell(fixed(corridor.localizable_m2, 2) + " (" + fixed(corridor.localizable_fraction * 100.0, 1) + "%)", 18,
               false)
       << "\n";
  }
  os << "\nk≥n: navigable area heard by at least n beacons. localizable: k ≥ 2, no mirror "
        "ambiguity, HDOP ≤ hdop_max.\n";
  return os.str();
}

}  // namespace sappo::coverage
