// The beam model's polar profiles, computed once per distinct link and shared.
#pragma once

#include <memory>

#include "sappo/coverage/hearing.hpp"

namespace sappo::coverage::detail {

// The profile of SPEC §14's heard set for g's link and heights (position and yaw do not
// matter: the profile is relative to the beacon). Computed on first use, then shared by every
// beacon with the same link, from any thread.
std::shared_ptr<const PolarProfile> shared_beam_profile(const HearingGeometry& g);

// d_min: the radius round the foot within which no bearing of the arc (|bearing| ≤ arc/2) is
// heard; d_max: the farthest distance heard at any bearing.
void profile_extent(const PolarProfile& profile, double arc_rad, double& d_min, double& d_max);

}  // namespace sappo::coverage::detail
