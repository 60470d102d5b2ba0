# floodline::compartments — rooms and tanks carved from the hull, loading conditions, flooding.
# CGAL is confined to src/carve_cgal.cpp (hull ∩ box by corefinement, once per compartment).
add_library(floodline_compartments
  src/compartment.cpp
  src/loading.cpp
  src/flooding.cpp
  src/carve_cgal.cpp)
add_library(floodline::compartments ALIAS floodline_compartments)
set_target_properties(floodline_compartments PROPERTIES EXPORT_NAME compartments OUTPUT_NAME floodline_compartments)
target_include_directories(floodline_compartments PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(floodline_compartments PUBLIC floodline::hull
                      PRIVATE CGAL::CGAL $<BUILD_INTERFACE:floodline_warnings>)
set_source_files_properties(src/carve_cgal.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-pedantic")
install(TARGETS floodline_compartments EXPORT floodlineTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
