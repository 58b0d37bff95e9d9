// libFuzzer's entry point for one harness, chosen at compile time (SAPPO_FUZZ_HARNESS names
// it): a fault found in the outcome aborts, so that libFuzzer keeps the input that caused it.
#include <cstdio>
#include <cstdlib>

#include "harnesses.hpp"

#ifndef SAPPO_FUZZ_HARNESS
#error "SAPPO_FUZZ_HARNESS must name a harness"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sappo::fuzz::Harness run = sappo::fuzz::harness(SAPPO_FUZZ_HARNESS);
  if (run == nullptr) std::abort();
  const std::string fault = run(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!fault.empty()) {
    std::fprintf(stderr, "sappo fuzz %s: %s\n", SAPPO_FUZZ_HARNESS, fault.c_str());
    std::abort();
  }
  return 0;
}
