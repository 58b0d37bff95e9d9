#include "sappo/firmware_config/radio.hpp"

#include <set>
#include <string>

namespace sappo::firmware_config {
namespace {

// The byte the hash proposes, or the next good one after it (deterministic, never loops:
// most bytes are good).
std::uint8_t good_byte_from(std::uint64_t bits) {
  auto b = static_cast<std::uint8_t>(bits & 0xFF);
  while (!good_address_byte(b)) b = static_cast<std::uint8_t>(b + 1);
  return b;
}

}  // namespace

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

bool good_address_byte(std::uint8_t byte) {
  if (byte == 0x00 || byte == 0xFF || byte == 0x55 || byte == 0xAA) return false;
  int changes = 0;
  for (int bit = 1; bit < 8; ++bit) changes += ((byte >> bit) & 1) != ((byte >> (bit - 1)) & 1);
  return changes >= 3;
}

bool overlaps_busy_wifi(int nrf_channel) {
  const int mhz = 2400 + nrf_channel;
  for (int centre : {2412, 2437, 2462}) {
    if (mhz >= centre - 11 && mhz <= centre + 11) return true;
  }
  return false;
}

RadioPlan plan_radio(std::string_view key, int beacon_count, std::optional<int> channel) {
  RadioPlan plan;
  const std::string k(key);
  const int span = kLastDerivedChannel - kFirstDerivedChannel + 1;
  plan.nrf_channel = channel ? *channel : kFirstDerivedChannel + static_cast<int>(fnv1a64(k + "/channel") % span);
  const std::uint64_t house = fnv1a64(k + "/house");
  std::uint8_t prefix[3];
  for (int i = 0; i < 3; ++i) prefix[i] = good_byte_from(house >> (8 * i));
  plan.sync_house_code = good_byte_from(fnv1a64(k + "/sync"));

  std::set<std::pair<std::uint8_t, std::uint8_t>> used;
  auto address = [&](const std::string& who) {
    for (int attempt = 0;; ++attempt) {
      const std::uint64_t h = fnv1a64(k + "/" + who + "/" + std::to_string(attempt));
      const std::pair<std::uint8_t, std::uint8_t> low{good_byte_from(h), good_byte_from(h >> 8)};
      if (used.insert(low).second) {
        return PipeAddress{low.first, low.second, prefix[0], prefix[1], prefix[2]};
      }
    }
  };
  plan.robot_address = address("robot");
  for (int i = 0; i < beacon_count; ++i) {
    plan.beacon_addresses.push_back(address("beacon/" + std::to_string(i + 1)));
  }
  return plan;
}

}  // namespace sappo::firmware_config
