#!/bin/sh
# Set-up for a bare Debian 12 machine: installs what is missing, builds, then
#   sh setup.sh run    plans the built-in example house into out/
#   sh setup.sh test   runs the whole test suite
set -eu
mode=${1:-run}
case "$mode" in run|test) ;; *) echo "usage: sh setup.sh run|test" >&2; exit 2 ;; esac
cd "$(dirname "$0")"

# Debian 12 packages only; nothing is downloaded at build time.
packages="g++ cmake make libcgal-dev libboost-dev libeigen3-dev libnlopt-cxx-dev libosmesa6-dev
  libcli11-dev nlohmann-json3-dev libpng-dev libpolyclipping-dev libfreetype-dev fonts-dejavu-core
  libzip-dev libpugixml-dev"
if [ "$mode" = test ]; then
  # The tests also compile the generated firmware headers for the beacons' ATmega328 and a
  # Cortex-M4 robot, and fuzz the readers under clang's libFuzzer and sanitizers.
  packages="$packages libgtest-dev googletest libbenchmark-dev gcc-avr avr-libc binutils-avr
    gcc-arm-none-eabi libnewlib-arm-none-eabi clang-14 libclang-rt-14-dev clang-format-14"
fi
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  echo "== installing:$missing"
  $sudo apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends $missing
fi

jobs=$(nproc 2>/dev/null || echo 2)
if [ "$mode" = run ]; then
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSAPPO_BUILD_TESTS=OFF -DSAPPO_BUILD_BENCHMARKS=OFF
  cmake --build build -j"$jobs" --target sappo
  ./build/sappo plan -o out --threads "$jobs"
  echo "== the plan is in out/: report.md for the installer, plan.json, beacons.json, the maps in maps/, the firmware headers in firmware/"
else
  # The code is formatted (.clang-format), and a warning fails the build: both are CI's rules.
  # The sources' folders only: out/ (sh setup.sh run) and the build trees hold generated files.
  find bench cli core coverage examples firmware_config fuzz geometry planner render sweethome tests verification \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) -print | xargs clang-format-14 --dry-run --Werror
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DSAPPO_BUILD_TESTS=ON -DSAPPO_BUILD_BENCHMARKS=ON -DSAPPO_WERROR=ON
  cmake --build build -j"$jobs"
  ctest --test-dir build --output-on-failure -j"$jobs"
  # The fuzzers (fuzz/): a second tree under clang with AddressSanitizer and
  # UndefinedBehaviorSanitizer, each harness fuzzed for SAPPO_FUZZ_SECONDS (60) through CTest.
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
    -DSAPPO_BUILD_TESTS=OFF -DSAPPO_BUILD_BENCHMARKS=OFF -DSAPPO_BUILD_FUZZERS=ON
  cmake --build build-fuzz -j"$jobs" --target sappo_fuzzers
  ctest --test-dir build-fuzz --output-on-failure -j"$jobs"
fi
