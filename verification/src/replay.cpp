// The replay: the robot's radio zones as its header has them, one core per robot of the log,
// the log's rows grouped into cycles (verify.hpp).
#include "sappo/verification/verify.hpp"

#include <memory>
#include <utility>

namespace sappo::verification {

using firmware_config::build_deployment;
using firmware_config::HostDeployment;
using firmware_config::HostFix;
using firmware_config::HostLocalizer;
using firmware_config::localizer_options;

namespace {
// How much later than a quiet robot's own verdict a burst must still be inside a bounce's
// span to count as sent into it (verify's fixes may differ from the robot's by centimetres).
constexpr double kQuietSlack_s = 3e-4;
}  // namespace

// ---- RadioHouse, Robot: the robot's zones (firmware_config/templates/robot_zones.hpp)

struct RadioHouse::Impl {
  std::vector<std::unique_ptr<HostDeployment>> tables;  // zone z's table
  std::vector<std::vector<int>> members;                // zone z's members, plan indices
  std::vector<std::vector<int>> index_in;               // [z][plan index]: index in z's table, -1
  std::vector<int> room_zone;                           // floor plan room -> its zone
  std::vector<std::pair<int, int>> home;                // plan index -> (zone, index in its table)
};

RadioHouse::~RadioHouse() = default;
std::size_t RadioHouse::zones() const { return impl->tables.size(); }

const HostDeployment& RadioHouse::home_table(int beacon, int* index) const {
  const auto [zone, k] = impl->home[static_cast<std::size_t>(beacon)];
  *index = k;
  return *impl->tables[static_cast<std::size_t>(zone)];
}

geometry::Result<std::shared_ptr<const RadioHouse>> RadioHouse::make(const geometry::PlanFile& plan,
                                                                     int zone_max_beacons) {
  using Out = geometry::Result<std::shared_ptr<const RadioHouse>>;
  auto house = std::make_shared<RadioHouse>();
  house->impl = std::make_unique<Impl>();
  Impl& m = *house->impl;
  const std::size_t n = plan.beacons.size();
  firmware_config::FirmwareOptions fw;
  fw.zone_max_beacons = zone_max_beacons;
  auto zones = firmware_config::radio_zones(plan, fw);
  if (!zones.ok()) return Out::failure(*zones.error);
  if (zones.value->size() <= 1) {
    // One zone: the robot's header has no zones, its core the whole plan in plan order.
    m.tables.push_back(std::make_unique<HostDeployment>());
    if (auto error = build_deployment(plan, m.tables.back().get())) return Out::failure(*error);
    m.members.emplace_back();
    for (std::size_t i = 0; i < n; ++i) m.members[0].push_back(static_cast<int>(i));
    m.room_zone.assign(plan.floorplan.rooms.size(), 0);
  } else {
    if (auto error = firmware_config::build_zone_deployments(plan, fw, &m.tables)) return Out::failure(*error);
    m.room_zone.assign(plan.floorplan.rooms.size(), -1);
    for (std::size_t z = 0; z < zones.value->size(); ++z) {
      const auto& zone = (*zones.value)[z];
      m.members.push_back(zone.members);
      for (int r : zone.rooms) m.room_zone[static_cast<std::size_t>(r)] = static_cast<int>(z);
    }
  }
  m.index_in.assign(m.members.size(), std::vector<int>(n, -1));
  m.home.assign(n, {-1, -1});
  for (std::size_t z = 0; z < m.members.size(); ++z) {
    for (std::size_t k = 0; k < m.members[z].size(); ++k) {
      const auto i = static_cast<std::size_t>(m.members[z][k]);
      m.index_in[z][i] = static_cast<int>(k);
    }
  }
  // A beacon's home zone is its room's; it is a member there (its home members come first).
  for (std::size_t i = 0; i < n; ++i) {
    const int room = plan.floorplan.room_index(plan.beacons[i].room);
    const int z = room >= 0 ? m.room_zone[static_cast<std::size_t>(room)] : 0;
    if (z >= 0 && m.index_in[static_cast<std::size_t>(z)][i] >= 0) {
      m.home[i] = {z, m.index_in[static_cast<std::size_t>(z)][i]};
      continue;
    }
    for (std::size_t zz = 0; zz < m.members.size() && m.home[i].first < 0; ++zz) {
      if (m.index_in[zz][i] >= 0) m.home[i] = {static_cast<int>(zz), m.index_in[zz][i]};
    }
  }
  return Out::success(std::move(house));
}

Robot::Robot(std::shared_ptr<const RadioHouse> house, const core::LocalizerOptions<double>& options)
    : house_(std::move(house)), options_(options) {
  enter(0);
  switches_ = 0;
}
Robot::~Robot() = default;

void Robot::enter(int zone) {
  localizer_.reset();  // before its table may change: it points into it
  localizer_ = std::make_unique<HostLocalizer>(*house_->impl->tables[static_cast<std::size_t>(zone)], options_);
  zone_ = zone;
  lost_ = 0;
  ++switches_;
}

void Robot::update(double t_s, const LogRow* rows, std::size_t count, HostFix* fix, std::vector<int>* fix_beacons) {
  const RadioHouse::Impl& m = *house_->impl;
  const auto& index_in = m.index_in[static_cast<std::size_t>(zone_)];
  readings_.clear();
  plan_index_.clear();
  for (std::size_t k = 0; k < count; ++k) {
    // On this zone's channel only its table's beacons report (a guest under its id there).
    const int index = index_in[static_cast<std::size_t>(rows[k].beacon)];
    if (index < 0) {
      ++unheard_;
      continue;
    }
    readings_.push_back({index, rows[k].tof_us, rows[k].temperature_c});
    plan_index_.push_back(rows[k].beacon);
  }
  localizer_->update(core::Cycle<double>{t_s, readings_.data(), static_cast<int>(readings_.size())}, fix);
  fix_beacons->clear();
  for (int k = 0; k < fix->reading_count; ++k) {
    if (fix->reading_status[k] == core::ReadingStatus::kUsed)
      fix_beacons->push_back(plan_index_[static_cast<std::size_t>(k)]);
  }
  const int zones = static_cast<int>(m.tables.size());
  if (zones <= 1) return;  // no zones: the core alone, as in a house of one zone
  // Zones<T>::update: a usable fix in another zone's room moves the robot there; lost for
  // kZoneSearchCycles bursts, it tries the next zone.
  const int next = fix->usable() && fix->room >= 0 ? m.room_zone[static_cast<std::size_t>(fix->room)] : -1;
  if (fix->usable()) {
    lost_ = 0;
  } else if (++lost_ >= kZoneSearchCycles) {
    enter((zone_ + 1) % zones);
    return;
  }
  if (next >= 0 && next != zone_) enter(next);
}

// ---- Replayer

struct Replayer::State {
  std::shared_ptr<const RadioHouse> house;
  core::LocalizerOptions<double> options;
  double min_cycle_s = 0.0;
  struct RobotState {
    std::unique_ptr<Robot> robot;
    std::unique_ptr<HostFix> fix;
    std::optional<double> last_t_s;  // its previous cycle's burst
  };
  std::map<std::string, RobotState, std::less<>> robots;
};

Replayer::~Replayer() = default;

geometry::Result<std::unique_ptr<Replayer>> Replayer::make(const geometry::PlanFile& plan,
                                                           const VerifyOptions& options) {
  using Out = geometry::Result<std::unique_ptr<Replayer>>;
  auto house = RadioHouse::make(plan, options.zone_max_beacons);
  if (!house.ok()) return Out::failure(*house.error);
  std::unique_ptr<Replayer> r(new Replayer());
  r->state_ = std::make_unique<State>();
  State& st = *r->state_;
  st.house = std::move(*house.value);
  auto& o = st.options;
  o = localizer_options(plan);
  o.filter = options.filter;
  o.max_speed_mps = options.max_speed_mps;
  o.window = options.window;
  o.ema_alpha = options.ema_alpha;
  o.kalman_q_m2 = options.kalman_q_m2;
  o.track_alpha = options.track_alpha;
  o.track_beta = options.track_beta;
  o.motion_accel_psd = options.motion_accel_psd;
  o.set_motion_max_sigma(options.motion_max_sigma_m);
  o.motion_late_share = options.motion_late_share;
  st.min_cycle_s = plan.floorplan.system.min_cycle_ms * 1e-3;
  return Out::success(std::move(r));
}

std::size_t Replayer::zones() const { return state_->house->zones(); }

std::size_t Replayer::zone_switches() const {
  std::size_t n = 0;
  for (const auto& [name, r] : state_->robots) n += r.robot->zone_switches();
  return n;
}

std::size_t Replayer::unheard() const {
  std::size_t n = 0;
  for (const auto& [name, r] : state_->robots) n += r.robot->unheard();
  return n;
}

void Replayer::cycle(const LogRow* rows, std::size_t count, FixRecord* out) {
  State& st = *state_;
  const LogRow& first = rows[0];
  auto it = st.robots.find(first.robot);
  if (it == st.robots.end()) {
    State::RobotState fresh;
    fresh.robot = std::make_unique<Robot>(st.house, st.options);
    fresh.fix = std::make_unique<HostFix>();
    it = st.robots.emplace(first.robot, std::move(fresh)).first;
  }
  State::RobotState& state = it->second;
  HostFix& fix = *state.fix;
  // Before this cycle, as the robot would have decided when to burst: whether a wall bounce
  // of the previous burst could still beat a beacon's direct path (the quiet cycle's rule).
  // (10 µs of slack: a log's times are written to the microsecond.) A quiet robot bursts
  // right at the end of such a span; a replay whose fixes differ from the robot's (another
  // filter, lagging a moving robot by centimetres) puts the end a little later, so a burst
  // counts only if 300 µs (10 cm of flight) later it would still have been inside one.
  bool into_echoes = false;
  if (state.last_t_s && first.t_s - *state.last_t_s < st.min_cycle_s - 1e-5) {
    const double spacing = first.t_s - *state.last_t_s;
    const double temperature = first.temperature_c;
    auto& localizer = state.robot->localizer();
    auto inside = [&](double at) { return localizer.quiet_delay_s(at, st.min_cycle_s, temperature) > at + 1e-6; };
    into_echoes = inside(spacing) && inside(spacing + kQuietSlack_s);
  }
  state.last_t_s = first.t_s;
  FixRecord& r = *out;
  state.robot->update(first.t_s, rows, count, &fix, &r.beacons);
  r.into_echoes = into_echoes;
  r.robot = first.robot;
  r.cycle = first.cycle;
  r.t_s = first.t_s;
  r.status = fix.status;
  r.x = fix.position.x;
  r.y = fix.position.y;
  r.hdop = fix.hdop;
  r.used = fix.used;
  r.settled = fix.settled;
  r.room = fix.room;
}

bool CycleReader::next(std::vector<LogRow>* rows) {
  rows->clear();
  if (!started_) {
    started_ = true;
    LogRow row;
    if (reader_.next(&row)) ahead_ = std::move(row);
  }
  if (!ahead_) return false;
  rows->push_back(std::move(*ahead_));
  ahead_.reset();
  LogRow row;
  while (reader_.next(&row)) {
    if (row.cycle != rows->front().cycle || row.robot != rows->front().robot) {
      ahead_ = std::move(row);
      break;
    }
    rows->push_back(std::move(row));
  }
  return true;
}

geometry::Result<std::vector<FixRecord>> replay(const geometry::PlanFile& plan, const std::vector<LogRow>& log,
                                                const VerifyOptions& options) {
  auto replayer = Replayer::make(plan, options);
  if (!replayer.ok()) return geometry::Result<std::vector<FixRecord>>::failure(*replayer.error);
  std::vector<FixRecord> out;
  for (std::size_t i = 0; i < log.size();) {
    // One cycle: the consecutive rows of one robot and cycle number.
    std::size_t j = i;
    while (j < log.size() && log[j].cycle == log[i].cycle && log[j].robot == log[i].robot) ++j;
    FixRecord r;
    (*replayer.value)->cycle(&log[i], j - i, &r);
    out.push_back(std::move(r));
    i = j;
  }
  return geometry::Result<std::vector<FixRecord>>::success(std::move(out));
}

}  // namespace sappo::verification
