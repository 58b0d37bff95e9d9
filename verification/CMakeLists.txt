# Offline verification: time-of-flight logs and paths, the flight model and trajectories of the
# simulator, and the replay of a log through the robot's own core with its statistics.
sappo_add_library(verification
  SOURCES src/logs.cpp src/replay.cpp src/simulate.cpp src/verify.cpp src/verify_stream.cpp
  PUBLIC_DEPS sappo::geometry sappo::coverage sappo::firmware_config sappo::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
