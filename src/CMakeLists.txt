# floodline::engine — analyses over the layers, ship-file I/O; and the floodline command line.
add_library(floodline_engine
  io/ship_file.cpp
  io/offsets_csv.cpp
  io/calibration_file.cpp
  analysis.cpp
  calibration.cpp
  loadcase.cpp
  dynamics/floquet.cpp
  dynamics/gm_table.cpp
  dynamics/nonlinear.cpp
  dynamics/ship_roll.cpp
  report/plot.cpp
  report/report.cpp)
add_library(floodline::engine ALIAS floodline_engine)
set_target_properties(floodline_engine PROPERTIES EXPORT_NAME engine OUTPUT_NAME floodline_engine)
target_include_directories(floodline_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(floodline_engine PUBLIC floodline::regulations floodline::hull
                      PRIVATE yaml-cpp $<BUILD_INTERFACE:floodline_warnings>)
find_package(Boost REQUIRED)
find_package(NLopt REQUIRED)  # bounded least squares for calibration (BOBYQA)
target_link_libraries(floodline_engine PRIVATE NLopt::nlopt fmt::fmt nlohmann_json::nlohmann_json)
target_link_libraries(floodline_engine PRIVATE Boost::boost)

add_executable(floodline cli/main.cpp)
target_link_libraries(floodline PRIVATE floodline::engine CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                      floodline_warnings)

install(TARGETS floodline_engine EXPORT floodlineTargets)
install(TARGETS floodline)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
