# vl_stations: up to four synchronised station runners and their coordinator over TCP
# (ZeroMQ ROUTER/DEALER, JSON bodies; docs/formats.md §12, docs/architecture.md "Synchronised
# stations"). The station side implements vl_runner's GroupGate, so a station is the ordinary
# session runner following the group's directives.
if(NOT CPPZMQ_FOUND)
  message(WARNING "cppzmq (pkg-config) not found: vl_stations, `visemelab station` and `run --stations` are not built")
  return()
endif()

add_library(vl_stations
  src/messages.cpp
  src/clock_sync.cpp
  src/coordinator_state.cpp
  src/group_schedule.cpp
  src/coordinator.cpp
  src/station_link.cpp)
target_include_directories(vl_stations PUBLIC include PRIVATE ${PROJECT_SOURCE_DIR}/experiment/src)  # sqlite_util.hpp
target_link_libraries(vl_stations
  PUBLIC vl_runner vl_experiment vl_common nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::CPPZMQ SQLite::SQLite3 Threads::Threads)

# The protocol with fake stations in-process (threads over loopback TCP): no window, no audio.
vl_add_test(NAME stations_test
  SOURCES src/messages_test.cpp src/clock_sync_test.cpp src/coordinator_state_test.cpp src/coordinator_test.cpp
  LIBS vl_stations vl_experiment vl_test_support)
