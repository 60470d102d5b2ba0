# floodline::compartments — rooms and tanks carved from the hull, loading conditions, flooding.
# CGAL is confined to src/carve_cgal.cpp (hull ∩ box by corefinement, once per compartment).
add_library(floodline_compartments
  src/compartment.cpp
  src/loading.cpp
  src/flooding.cpp
  src/progressive.cpp
  src/carve_cgal.cpp)
add_library(floodline::compartments ALIAS floodline_compartments)
set_target_properties(floodline_compartments PROPERTIES EXPORT_NAME compartments OUTPUT_NAME floodline_compartments)
target_include_directories(floodline_compartments PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(floodline_compartments PUBLIC floodline::hull
                      PRIVATE CGAL::CGAL $<BUILD_INTERFACE:floodline_warnings>)
# SuiteSparse UMFPACK (Debian's libsuitesparse-dev has no CMake package): the sparse LU of the flooding
# network's Newton steps, through Eigen's UmfPackSupport.
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
target_include_directories(floodline_compartments PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(floodline_compartments PRIVATE ${UMFPACK_LIBRARY})
set_source_files_properties(src/carve_cgal.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-pedantic")
install(TARGETS floodline_compartments EXPORT floodlineTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
