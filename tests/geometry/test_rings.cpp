// The floor plan reader's ring rule (a room or obstacle must not cross or touch itself, nor fold
// back) against a brute force written here: every pair of edges, in integer centimetres, so
// that touching and collinear overlaps are decided exactly. The reader finds a fault with a
// sweep first and names it by the pairwise search; both must see what the brute force sees.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "random.hpp"
#include "sappo/geometry/io.hpp"

namespace sappo::test {
namespace {

struct P {
  std::int64_t x, y;
};
int orient(P a, P b, P c) {
  const std::int64_t v = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  return (v > 0) - (v < 0);
}
bool on_segment(P a, P b, P p) {
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}
bool meet(P a, P b, P c, P d) {
  const int o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) || (o3 == 0 && on_segment(c, d, a)) ||
         (o4 == 0 && on_segment(c, d, b));
}
// A consecutive repeat, a fold back at a vertex, or two edges that are not neighbours meeting.
bool brute_force_fault(const std::vector<P>& q) {
  const std::size_t n = q.size();
  for (std::size_t i = 0; i < n; ++i) {
    const P a = q[i], b = q[(i + 1) % n], c = q[(i + 2) % n];
    if (a.x == b.x && a.y == b.y) return true;
    if (orient(a, b, c) == 0 && (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) < 0) return true;
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;
      if (meet(a, b, q[j], q[(j + 1) % n])) return true;
    }
  }
  return false;
}

TEST(RingRule, TheReaderFindsTheCrossingsTheBruteForceFinds) {
  int faulty = 0, clean = 0;
  for (std::uint64_t seed = 1; seed <= 1500; ++seed) {
    PortableRandom rng(9100 + seed);
    const int n = rng.integer(3, 40);
    // Mostly a star around (2, 2) m, so that many are simple; some vertices thrown anywhere, on
    // a coarse lattice so that touching and collinear edges are common.
    const int step = rng.integer(1, 3) == 1 ? 25 : 1;
    std::vector<P> q;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * (k + rng.uniform(0.0, 0.9)) / n, r = rng.uniform(20.0, 190.0);
      P p{200 + static_cast<std::int64_t>(r * std::cos(a)), 200 + static_cast<std::int64_t>(r * std::sin(a))};
      if (rng.uniform() < 0.08) p = {rng.integer(0, 400), rng.integer(0, 400)};
      p.x = p.x / step * step, p.y = p.y / step * step;
      q.push_back(p);
    }
    std::string polygon;
    for (const P& p : q)
      polygon += (polygon.empty() ? "" : ", ") + std::string("[") + std::to_string(static_cast<double>(p.x) / 100.0) +
                 ", " + std::to_string(static_cast<double>(p.y) / 100.0) + "]";
    const std::string text =
        R"({"format": "sappo-floorplan", "version": 1, "rooms": [{"id": "r", "polygon": [)" + polygon + "]}]}";
    const auto r = geometry::parse_floorplan(text, "ring.json");
    const bool crossing_refused = !r.ok() && (r.error->message.find("self-intersecting") != std::string::npos ||
                                              r.error->message.find("repeats vertex") != std::string::npos);
    // A ring may be closed by repeating its first vertex (SPEC §4): the same ring.
    std::vector<P> ring = q;
    if (ring.size() > 3 && ring.front().x == ring.back().x && ring.front().y == ring.back().y) ring.pop_back();
    const bool fault = brute_force_fault(ring);
    // A ring of fewer than three distinct points or on one line is refused before crossings.
    if (!r.ok() && !crossing_refused &&
        (r.error->message.find("distinct") != std::string::npos ||
         r.error->message.find("zero area") != std::string::npos)) {
      continue;
    }
    EXPECT_EQ(crossing_refused, fault) << "seed " << seed << ": " << text << "\n"
                                       << (r.ok() ? std::string("accepted") : r.error->str());
    (fault ? faulty : clean) += 1;
  }
  // Both kinds in numbers, or the test says nothing.
  EXPECT_GT(faulty, 300);
  EXPECT_GT(clean, 300);
}

}  // namespace
}  // namespace sappo::test
