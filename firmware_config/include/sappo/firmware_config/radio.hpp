// The house's radio identity: one nRF24L01 channel, a 5-byte pipe address per beacon and one
// for the robot, and the 433 MHz sync frame's house code, all derived from a key (by default
// the floor plan's name) so that regenerating gives the same radios.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace sappo::firmware_config {

using PipeAddress = std::array<std::uint8_t, 5>;  // least significant byte first, as on air

// Derived channels: 2474..2481 MHz, above Wi-Fi channel 11 (2451-2473 MHz, and channels 1
// and 6 below it) and inside the 2400-2483.5 MHz ISM band. Channels above 83 are quieter but
// outside the band most countries allow.
inline constexpr int kFirstDerivedChannel = 74;
inline constexpr int kLastDerivedChannel = 81;

struct RadioPlan {
  int nrf_channel = kFirstDerivedChannel;
  PipeAddress robot_address{};
  std::vector<PipeAddress> beacon_addresses;  // in plan order
  std::uint8_t sync_house_code = 0;
};

// A byte fit for an address: not 0x00, 0xFF, 0x55 or 0xAA (the preamble's pattern and
// constant levels, which the nRF24L01 datasheet warns give false matches), with at least three
// level changes inside it.
bool good_address_byte(std::uint8_t byte);

// Addresses differ in their two low bytes and share three house bytes; all are distinct from
// each other and from the robot's.
RadioPlan plan_radio(std::string_view key, int beacon_count, std::optional<int> channel);

// Whether an nRF24L01 channel (2400 + ch MHz, 1 MHz wide at 1 Mbps) overlaps Wi-Fi channels
// 1, 6 or 11 (their centres ± 11 MHz).
bool overlaps_busy_wifi(int nrf_channel);

std::uint64_t fnv1a64(std::string_view text);

}  // namespace sappo::firmware_config
