find_package(benchmark REQUIRED)
add_executable(bench_hull bench_hull.cpp)
target_link_libraries(bench_hull PRIVATE floodline::hull floodline_test_support benchmark::benchmark floodline_warnings)
# Each benchmark runs in CI for a moment (label benchmark) so it cannot rot; real figures: docs/performance.md.
add_test(NAME bench.hull.smoke COMMAND bench_hull --benchmark_min_time=0.01)
set_tests_properties(bench.hull.smoke PROPERTIES LABELS benchmark)

add_executable(bench_compartments bench_compartments.cpp)
target_link_libraries(bench_compartments PRIVATE floodline::compartments floodline_test_support benchmark::benchmark
                      floodline_warnings)
add_test(NAME bench.compartments.smoke COMMAND bench_compartments --benchmark_min_time=0.01)
set_tests_properties(bench.compartments.smoke PROPERTIES LABELS benchmark)

add_executable(bench_index bench_index.cpp)
target_link_libraries(bench_index PRIVATE floodline::io benchmark::benchmark floodline_warnings)
target_compile_definitions(bench_index PRIVATE FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
add_test(NAME bench.index.smoke COMMAND bench_index --benchmark_filter=BM_CargoShipIndex/2)
set_tests_properties(bench.index.smoke PROPERTIES LABELS benchmark)

add_executable(bench_dynamics bench_dynamics.cpp)
target_link_libraries(bench_dynamics PRIVATE floodline::dynamics benchmark::benchmark floodline_warnings)
add_test(NAME bench.dynamics.smoke COMMAND bench_dynamics --benchmark_filter=BM_InceStrutt1000x1000/100|BM_Floquet|BM_SafeBasin/50
         --benchmark_min_time=0.01)
set_tests_properties(bench.dynamics.smoke PROPERTIES LABELS benchmark)

add_executable(bench_calibration bench_calibration.cpp)
target_link_libraries(bench_calibration PRIVATE floodline::io benchmark::benchmark floodline_warnings)
target_compile_definitions(bench_calibration PRIVATE FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
add_test(NAME bench.calibration.smoke COMMAND bench_calibration --benchmark_min_time=0.01)
set_tests_properties(bench.calibration.smoke PROPERTIES LABELS benchmark)
