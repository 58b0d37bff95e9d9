// The colours of the maps, in one place so that the legend and the drawing cannot disagree.
#pragma once

#include <array>

#include "painter.hpp"

namespace sappo::render::palette {

inline constexpr Rgba background{255, 255, 255};
inline constexpr Rgba unreachable{0xF1, 0xEC, 0xE2};  // in a room, beyond the robot's reach

// Layer `count`: beacons hearing the robot, 0, 1, 2, 3 or more (ColorBrewer RdYlGn steps,
// with grey for nothing: no beacon is a lack, not a bad value).
inline constexpr std::array<Rgba, 4> count{
    {{0xCF, 0xCF, 0xCF}, {0xFE, 0xE0, 0x8B}, {0x91, 0xCF, 0x60}, {0x1A, 0x98, 0x50}}};

// Layers `hdop` and `error`: why a point is not localizable, in neutral greys beside viridis.
inline constexpr Rgba few_beacons{0xB4, 0xB4, 0xB4};    // heard by fewer than two
inline constexpr Rgba poor_geometry{0xDC, 0xDC, 0xDC};  // HDOP above hdop_max
inline constexpr Rgba ambiguous_base = poor_geometry;
inline constexpr Rgba hatch{0x4A, 0x4A, 0x4A};  // mirror ambiguity, on any layer

inline constexpr Rgba wall{0x22, 0x22, 0x22};
inline constexpr Rgba door_mark{0x55, 0x55, 0x55};
inline constexpr Rgba closed_door{0xA0, 0x67, 0x3A};  // a wooden leaf across the opening
inline constexpr Rgba beacon{0xD6, 0x27, 0x28};
inline constexpr Rgba beacon_edge{255, 255, 255};
inline constexpr Rgba route{160, 32, 140};  // circulation routes: magenta, apart from every layer
inline constexpr Rgba text{0x1A, 0x1A, 0x1A};
inline constexpr Rgba halo{255, 255, 255};
inline constexpr Rgba faint_text{0x55, 0x55, 0x55};

// Viridis (perceptually uniform, readable in grey and by colour-blind readers) at t in [0, 1].
Rgba viridis(double t);

// Where the colour bar starts: HDOP 1 (four beacons all around); values below it clamp.
inline constexpr double kHdopFloor = 1.0;
// Viridis over HDOP kHdopFloor .. hdop_max: the colour of a localizable point.
Rgba for_hdop(double hdop, double hdop_max);

// Obstacles from light slate (floor level) to dark slate (ceiling height and above).
Rgba obstacle(double height_m, double ceiling_m);

// `c` scaled towards black by `shade` in [0, 1] (1 keeps it), alpha kept.
Rgba shaded(Rgba c, double shade);

}  // namespace sappo::render::palette
