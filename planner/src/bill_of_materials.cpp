#include "bill_of_materials.hpp"

#include <algorithm>
#include <vector>

#include "report_text.hpp"

namespace sappo::planner::detail {
namespace {

// Unit costs. The seed prices the receivers and the radio (§9.1-9.2); the rest are our
// assumptions for common modules in 2025, marked as such in the report.
struct Part {
  const char* name;
  double unit_eur;
  bool from_seed;
};
constexpr Part kReceiver{"HC-SR04 module, emitter removed (receiver)", 1.00, true};
constexpr Part kEmitter{"HC-SR04 module (robot ring emitter)", 1.00, true};
constexpr Part kLongRange{"SRF02 transducer", 30.00, true};
constexpr Part kRadio{"nRF24L01 radio", 0.60, true};
constexpr Part kSync{"433 MHz receiver (sync)", 0.50, false};
constexpr Part kSyncTx{"433 MHz transmitter (sync)", 0.50, false};
constexpr Part kMcu{"ATmega328P with 16 MHz crystal", 2.50, false};
constexpr Part kMains{"230 V to 5 V module and 3.3 V regulator", 2.50, false};
constexpr Part kBattery{"two battery packs (5 V and 3.3 V) with holders", 4.00, false};
constexpr Part kBoard{"PCB and enclosure", 2.00, false};

}  // namespace

void write_bill_of_materials(std::ostream& md, const PlanResult& plan, int mains_total) {
  const auto& sys = plan.floorplan.system;
  md << "\n## Bill of materials\n\n";
  int transducers = 0, long_range = 0;
  for (const auto& b : plan.beacons) {
    (b.transducer == "hc-sr04" ? transducers : long_range) += b.transducer_count();
  }
  const int n = static_cast<int>(plan.beacons.size());
  const int battery = n - mains_total;
  struct Line {
    Part part;
    int count;
  };
  std::vector<Line> lines = {{kReceiver, transducers}, {kLongRange, long_range}, {kRadio, n}, {kSync, n}, {kMcu, n},
                             {kMains, mains_total},    {kBattery, battery},      {kBoard, n}};
  const int ring = std::max(sys.ring_sides, 1);
  std::vector<Line> robot = {{kEmitter, ring}, {kRadio, 1}, {kSyncTx, 1}};
  md << "| item | count | unit | total | price from |\n|---|---|---|---|---|\n";
  double total = 0.0;
  auto line = [&](const Line& l, const char* prefix) {
    if (l.count == 0) return;
    const double t = l.part.unit_eur * l.count;
    total += t;
    md << "| " << prefix << l.part.name << " | " << l.count << " | " << fixed(l.part.unit_eur, 2) << " € | "
       << fixed(t, 2) << " € | " << (l.part.from_seed ? "seed §9" : "our estimate") << " |\n";
  };
  for (const auto& l : lines) line(l, "beacons: ");
  for (const auto& l : robot) line(l, "robot: ");
  md << "| **total** | | | **" << fixed(total, 2) << " €** | |\n";
  md << "\nThe robot's own microcontroller is not counted.\n";
}

}  // namespace sappo::planner::detail
