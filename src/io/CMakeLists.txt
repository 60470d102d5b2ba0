# floodline::io — files in and out: ship files (yaml-cpp, with line numbers), calibration plans, offsets and
# GM tables (CSV); one JSON serialiser per result type (nlohmann-json), used by the command line and the
# report alike.
add_library(floodline_io src/ship_file.cpp src/offsets_csv.cpp src/calibration_file.cpp src/gm_table_csv.cpp
            src/text.cpp src/json.cpp src/study_file.cpp)
add_library(floodline::io ALIAS floodline_io)
set_target_properties(floodline_io PROPERTIES EXPORT_NAME io OUTPUT_NAME floodline_io)
target_include_directories(floodline_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(floodline_io PUBLIC floodline::engine nlohmann_json::nlohmann_json
                      PRIVATE yaml-cpp fmt::fmt $<BUILD_INTERFACE:floodline_warnings>)
install(TARGETS floodline_io EXPORT floodlineTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
