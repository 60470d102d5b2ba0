# floodline::hull — geometry of the watertight envelope, exact hydrostatics, equilibrium, GZ.
# CGAL is confined to src/mesh_cgal.cpp (reading, writing and validating meshes) and src/mesh_repair_cgal.cpp
# (repairing them); the hydrostatic kernels use Eigen only.
add_library(floodline_hull
  src/lofting.cpp
  src/hull.cpp
  src/hydrostatics.cpp
  src/equilibrium.cpp
  src/waves.cpp
  src/mesh_cgal.cpp
  src/stl.cpp
  src/off_ply.cpp
  src/mesh_repair_cgal.cpp
  src/parametric.cpp)
add_library(floodline::hull ALIAS floodline_hull)
set_target_properties(floodline_hull PROPERTIES EXPORT_NAME hull OUTPUT_NAME floodline_hull)
target_include_directories(floodline_hull PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Boost REQUIRED)
target_link_libraries(floodline_hull PUBLIC floodline::base Eigen3::Eigen
                      PRIVATE CGAL::CGAL Boost::boost $<BUILD_INTERFACE:floodline_warnings>)
# The kernel is compiled for AVX-512, AVX2 and baseline x86-64 (target_clones, src/hydrostatics.cpp); AVX-512
# allows fused multiply-adds, and without this the clones would round differently and the results would
# depend on the machine. Unrolling its loops (the leaves' triangles and edges) and leaving its scalar code
# unpacked (GCC's straight-line vectoriser pairs the walk's doubles with more shuffles than it saves) keep
# every operation and its order, so the same bits (measured: unrolling 1.5 % off the hull's kernel call and
# 5 % off a room's, the vectoriser off 3-4 % more; docs/performance.md).
# The corner batch's lanes are explicit vector types, which neither flag touches.
set_source_files_properties(src/hydrostatics.cpp PROPERTIES COMPILE_OPTIONS
                            "-ffp-contract=off;-funroll-loops;-fno-tree-slp-vectorize")
# CGAL's headers would otherwise trip our warning flags.
set_source_files_properties(src/mesh_cgal.cpp src/mesh_repair_cgal.cpp PROPERTIES COMPILE_OPTIONS "-Wno-conversion;-Wno-shadow;-Wno-pedantic")
install(TARGETS floodline_hull EXPORT floodlineTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
