# floodline::base — below hull: the error hierarchy, constants, Environment, the one deterministic
# parallel_for and the progress callback type. Nothing numeric of a ship lives here.
find_package(Threads REQUIRED)
add_library(floodline_base src/parallel.cpp src/environment.cpp)
add_library(floodline::base ALIAS floodline_base)
set_target_properties(floodline_base PROPERTIES EXPORT_NAME base OUTPUT_NAME floodline_base)
target_include_directories(floodline_base PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(floodline_base PUBLIC Threads::Threads PRIVATE $<BUILD_INTERFACE:floodline_warnings>)
install(TARGETS floodline_base EXPORT floodlineTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
