#include "support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace sappo::test {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

std::string data_path(const std::string& name) { return std::string(SAPPO_TEST_DATA) + "/" + name; }
std::string example_path(const std::string& name) { return std::string(SAPPO_EXAMPLES) + "/" + name; }

std::vector<Record> load_records(const std::string& file, const std::string& key) {
  const auto doc = nlohmann::json::parse(read_file(data_path(file)));
  std::vector<Record> out;
  for (const auto& item : doc.at(key)) out.push_back({item.at("name").get<std::string>(), item});
  if (out.empty()) throw std::runtime_error(file + ": no records under '" + key + "'");
  return out;
}

FloorPlan plan_from_text(const std::string& text, const std::string& name) {
  auto loaded = geometry::parse_floorplan(text, name);
  if (!loaded.ok()) throw std::runtime_error("floor plan rejected: " + loaded.error->str());
  return *loaded.value;
}

FloorPlan plan_from_json(const nlohmann::json& doc, const std::string& name) {
  return plan_from_text(doc.dump(), name);
}

std::vector<Beacon> beacons_from_json(const nlohmann::json& beacons_array, const FloorPlan& plan) {
  nlohmann::json doc = {{"format", "sappo-beacons"}, {"version", 1}, {"beacons", beacons_array}};
  auto loaded = geometry::parse_beacons(doc.dump(), "beacons.json", plan);
  if (!loaded.ok()) throw std::runtime_error("beacons rejected: " + loaded.error->str());
  return *loaded.value;
}

FloorPlan example_house() { return plan_from_text(read_file(example_path("house.json")), "house.json"); }

std::vector<Beacon> example_beacons(const FloorPlan& house) {
  auto loaded = geometry::parse_beacons(read_file(example_path("house.beacons.json")), "house.beacons.json", house);
  if (!loaded.ok()) throw std::runtime_error("beacons rejected: " + loaded.error->str());
  return *loaded.value;
}

Vec2 Motion::apply(Vec2 p) const {
  if (mirror) p.x = -p.x;
  const double a = angle_deg * geometry::kPi / 180.0;
  const double c = std::cos(a), s = std::sin(a);
  return {c * p.x - s * p.y + shift.x, s * p.x + c * p.y + shift.y};
}

double Motion::apply_yaw_deg(double yaw) const { return (mirror ? 180.0 - yaw : yaw) + angle_deg; }

FloorPlan moved(const FloorPlan& plan, const Motion& m) {
  FloorPlan out = plan;
  auto move_ring = [&](geometry::Ring& ring) {
    for (auto& v : ring) v = m.apply(v);
  };
  for (auto& r : out.rooms) {
    move_ring(r.polygon);
    for (auto& o : r.obstacles) move_ring(o.polygon);
    for (auto& s : r.no_mount) s = {m.apply(s.a), m.apply(s.b)};
  }
  for (auto& o : out.openings) o.segment = {m.apply(o.segment.a), m.apply(o.segment.b)};
  for (auto& p : out.outlets) p = m.apply(p);
  return plan_from_text(geometry::floorplan_to_json(out), "moved.json");
}

std::vector<Beacon> moved(const std::vector<Beacon>& beacons, const Motion& m, const FloorPlan& moved_plan) {
  std::vector<Beacon> out = beacons;
  for (auto& b : out) {
    const Vec2 p = m.apply(b.position());
    b.x = p.x;
    b.y = p.y;
    b.yaw_deg = m.apply_yaw_deg(b.yaw_deg);
  }
  auto loaded = geometry::parse_beacons(geometry::beacons_to_json(out), "moved.beacons.json", moved_plan);
  if (!loaded.ok()) throw std::runtime_error("moved beacons rejected: " + loaded.error->str());
  return *loaded.value;
}

std::string temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("sappo-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}
}  // namespace

RunResult run_sappo(const std::vector<std::string>& args) {
  const std::string dir = temp_dir("run");
  std::string cmd = quote(SAPPO_BINARY);
  for (const auto& a : args) cmd += " " + quote(a);
  cmd += " >" + quote(dir + "/out") + " 2>" + quote(dir + "/err");
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(dir + "/out");
  r.err = read_file(dir + "/err");
  std::filesystem::remove_all(dir);
  return r;
}

}  // namespace sappo::test
