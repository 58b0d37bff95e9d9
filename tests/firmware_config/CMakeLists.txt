# Tests of the localization core and the firmware headers (docs/firmware.md).

sappo_add_test(test_firmware_generator SOURCES test_firmware_generator.cpp
               LIBS sappo::firmware_config sappo_test_support)
target_compile_definitions(test_firmware_generator PRIVATE
  SAPPO_CORE_INCLUDE_DIR="${PROJECT_SOURCE_DIR}/core/include")
sappo_add_test(test_firmware_zones SOURCES test_firmware_zones.cpp
               LIBS sappo::firmware_config sappo_test_support LABELS slow)

# The generated headers on the beacons' and the robot's own compilers. setup.sh installs them
# (gcc-avr avr-libc binutils-avr gcc-arm-none-eabi libnewlib-arm-none-eabi); a missing one makes
# these tests fail, never skip.
find_program(SAPPO_AVR_GCC avr-gcc)
find_program(SAPPO_AVR_GXX avr-g++)
find_program(SAPPO_AVR_SIZE avr-size)
find_program(SAPPO_ARM_GCC arm-none-eabi-gcc)
find_program(SAPPO_ARM_GXX arm-none-eabi-g++)
find_program(SAPPO_ARM_NM arm-none-eabi-nm)
foreach(tool SAPPO_AVR_GCC SAPPO_AVR_GXX SAPPO_AVR_SIZE SAPPO_ARM_GCC SAPPO_ARM_GXX SAPPO_ARM_NM)
  if(NOT ${tool})
    message(WARNING "${tool} not found: the firmware cross-compile tests will fail "
                    "(install gcc-avr avr-libc binutils-avr gcc-arm-none-eabi libnewlib-arm-none-eabi)")
    set(${tool} "")
  endif()
endforeach()
sappo_add_test(test_firmware_targets SOURCES test_firmware_targets.cpp LIBS sappo::coverage sappo_test_support)
sappo_add_test(test_firmware_zone_targets SOURCES test_firmware_zone_targets.cpp LIBS sappo_test_support LABELS slow)
foreach(test test_firmware_targets test_firmware_zone_targets)
target_compile_definitions(${test} PRIVATE
  SAPPO_AVR_GCC="${SAPPO_AVR_GCC}" SAPPO_AVR_GXX="${SAPPO_AVR_GXX}"
  SAPPO_AVR_SIZE="${SAPPO_AVR_SIZE}" SAPPO_ARM_GCC="${SAPPO_ARM_GCC}" SAPPO_ARM_GXX="${SAPPO_ARM_GXX}"
  SAPPO_ARM_NM="${SAPPO_ARM_NM}" SAPPO_HOST_CXX="${CMAKE_CXX_COMPILER}"
  SAPPO_FIRMWARE_TARGETS="${CMAKE_CURRENT_SOURCE_DIR}/targets")
endforeach()

