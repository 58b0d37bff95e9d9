// What the robot's core makes of sappo_deployment.h's hearing model: loaded from the header's
// tables in float, as the robot runs it, it prints for every point of a 0.1 m grid over each
// room (cell centres) and every beacon one line "x y beacon heard margin_db" (heard: the core's
// Deployment::hears; margin_db: its link margin, 0 under the sector). The test suite builds it
// on the host from headers `sappo firmware` wrote and compares the lines with the tool's own
// hearing of the plan. The first line is "model N" (SAPPO_HEARING_MODEL).
#include <stdio.h>

#include "sappo_deployment.h"

namespace {
sappo_deployment::Deployment<float> the_deployment;
}  // namespace

int main() {
  const char* error = nullptr;
  if (!sappo_deployment::load(&the_deployment, &error)) {
    printf("load failed: %s\n", error ? error : "?");
    return 1;
  }
  printf("model %u\n", static_cast<unsigned>(SAPPO_HEARING_MODEL));
  const bool beam = the_deployment.hearing_model == sappo::core::HearingModel::kBeam;
  for (int r = 0; r < the_deployment.room_count(); ++r) {
    sappo::core::Vec2<float> lo = the_deployment.room_vertices(r)[0], hi = lo;
    for (int i = 1; i < the_deployment.room_vertex_count(r); ++i) {
      const sappo::core::Vec2<float> v = the_deployment.room_vertices(r)[i];
      lo = {v.x < lo.x ? v.x : lo.x, v.y < lo.y ? v.y : lo.y};
      hi = {v.x > hi.x ? v.x : hi.x, v.y > hi.y ? v.y : hi.y};
    }
    // Integer steps: the same points on the host whatever float makes of a running sum.
    const int nx = static_cast<int>((hi.x - lo.x) / 0.1f), ny = static_cast<int>((hi.y - lo.y) / 0.1f);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const sappo::core::Vec2<float> p{lo.x + 0.1f * (static_cast<float>(i) + 0.5f),
                                         lo.y + 0.1f * (static_cast<float>(j) + 0.5f)};
        if (the_deployment.room_at(p) != r) continue;
        for (int b = 0; b < the_deployment.beacon_count(); ++b) {
          const float margin = beam ? the_deployment.link_margin_db(b, p) : 0.0f;
          printf("%.9g %.9g %d %d %.6g\n", static_cast<double>(p.x), static_cast<double>(p.y), b,
                 the_deployment.hears(b, p) ? 1 : 0, static_cast<double>(margin));
        }
      }
    }
  }
  return 0;
}
