find_package(GTest REQUIRED)
include(GoogleTest)

# Test fixtures shared by the suites (hull builders, temporary files).
add_library(floodline_test_support INTERFACE)
target_include_directories(floodline_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

add_executable(test_hull hull/waves_test.cpp
  hull/box_barge_test.cpp
  hull/wigley_test.cpp
  hull/properties_test.cpp
  hull/equilibrium_test.cpp
  hull/mesh_test.cpp
  hull/mesh_repair_test.cpp
  hull/parametric_test.cpp
  hull/flat_faces_test.cpp)
target_link_libraries(test_hull PRIVATE floodline::hull floodline_test_support GTest::gtest_main floodline_warnings)
gtest_discover_tests(test_hull PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The kernel's instruction-set clones must round alike: no fused multiply-add in the hull library (objdump
# comes with binutils, which the compiler needs; CMake finds it).
if(NOT CMAKE_OBJDUMP)
  message(FATAL_ERROR "objdump not found (binutils): the test hull.no_fused_multiply_add needs it")
endif()
add_test(NAME hull.no_fused_multiply_add
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/hull/no_fused_multiply_add_test.sh ${CMAKE_OBJDUMP}
                 $<TARGET_FILE:floodline_hull>)
set_tests_properties(hull.no_fused_multiply_add PROPERTIES LABELS unit)

# Its own executable: it replaces the global operator new to count the hot path's allocations.
add_executable(test_hull_allocations hull/allocations_test.cpp)
target_link_libraries(test_hull_allocations PRIVATE floodline::hull floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_hull_allocations PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_compartments compartments/flooding_test.cpp compartments/progressive_test.cpp
                                 compartments/progressive_floating_test.cpp)
target_link_libraries(test_compartments PRIVATE floodline::compartments floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_compartments PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_regulations regulations/solas_b1_test.cpp regulations/index_test.cpp regulations/intact_test.cpp regulations/second_generation_test.cpp
                                regulations/intermediate_test.cpp)
target_link_libraries(test_regulations PRIVATE floodline::regulations floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_regulations PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

find_package(GSL REQUIRED)  # test-only oracle: Mathieu characteristic values
add_executable(test_dynamics dynamics/dynamics_test.cpp dynamics/nonlinear_test.cpp dynamics/roll_damping_test.cpp
                             dynamics/wave_roll_test.cpp)
target_link_libraries(test_dynamics PRIVATE floodline::io floodline_test_support GTest::gtest_main GSL::gsl
                      floodline_warnings)
target_compile_definitions(test_dynamics PRIVATE FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                           FLOODLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_dynamics PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_engine engine/calibration_test.cpp engine/study_test.cpp engine/roll_test.cpp engine/criteria_test.cpp
                           engine/wave_roll_test.cpp engine/flat_faces_ships_test.cpp
                           engine/capsize_verdicts_test.cpp)
target_link_libraries(test_engine PRIVATE floodline::io floodline_test_support GTest::gtest_main floodline_warnings)
target_compile_definitions(test_engine PRIVATE FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                           FLOODLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_engine PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_io io/ship_file_test.cpp io/fuzz_regressions_test.cpp)
target_link_libraries(test_io PRIVATE floodline::io floodline_test_support GTest::gtest_main floodline_warnings)
target_compile_definitions(test_io PRIVATE FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
                           FLOODLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_io PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_cli cli/cli_test.cpp cli/real_ships_test.cpp)
target_link_libraries(test_cli PRIVATE floodline::hull floodline_test_support GTest::gtest_main nlohmann_json::nlohmann_json
                      floodline_warnings)
target_compile_definitions(test_cli PRIVATE
  FLOODLINE_EXE="$<TARGET_FILE:floodline>"
  FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FLOODLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_cli floodline)
gtest_discover_tests(test_cli PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
add_test(NAME cli.index_is_deterministic
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/determinism_test.sh $<TARGET_FILE:floodline> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/determinism)
set_tests_properties(cli.index_is_deterministic PROPERTIES LABELS unit TIMEOUT 300)

add_test(NAME cli.study
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/study_test.sh $<TARGET_FILE:floodline> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/study)
set_tests_properties(cli.study PROPERTIES LABELS unit TIMEOUT 300)

# The reference study reproduced by the reconstructed Ro-Ro ship (label regression).
add_executable(test_regression regression/reference_study_test.cpp)
target_link_libraries(test_regression PRIVATE floodline::io floodline_test_support GTest::gtest_main
                      floodline_warnings)
target_compile_definitions(test_regression PRIVATE
  FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FLOODLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_regression PROPERTIES LABELS regression DISCOVERY_TIMEOUT 60)

add_executable(test_dynamics_slow dynamics/lyapunov_slow_test.cpp)
target_link_libraries(test_dynamics_slow PRIVATE floodline::dynamics floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_dynamics_slow PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)

# Every example ship runs through the command line (examples double as documentation), and its output is
# compared number by number with the committed baseline (tests/golden: commands.txt, out/, compare.cpp).
add_executable(golden_compare golden/compare.cpp)
target_link_libraries(golden_compare PRIVATE floodline_warnings)
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/golden/commands.txt golden_lines)
set(golden_tests "")
foreach(line IN LISTS golden_lines)
  if(line MATCHES "^#" OR NOT line MATCHES "\\|")
    continue()
  endif()
  string(REGEX REPLACE "^ *([^ |]+) *\\|.*$" "\\1" golden_name "${line}")
  string(REGEX REPLACE "^[^|]*\\| *" "" golden_args "${line}")
  separate_arguments(golden_args UNIX_COMMAND "${golden_args}")
  add_test(NAME example.${golden_name}
           COMMAND golden_compare ${CMAKE_CURRENT_SOURCE_DIR}/golden/out/${golden_name} -- $<TARGET_FILE:floodline>
                   ${golden_args}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  list(APPEND golden_tests example.${golden_name})
endforeach()
set_tests_properties(${golden_tests} PROPERTIES LABELS example)
set(ex ${PROJECT_SOURCE_DIR}/examples)

# The report in headless Chromium: no console errors, every figure displayed, a screenshot (tests/report).
add_test(NAME report.browser.box-barge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:floodline> ${ex}/box-barge/ship.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/report-box-barge 12 "Intact stability" "passes" "Poincaré map" "Every damage case")
add_test(NAME report.browser.capsizing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:floodline>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/report/capsizing-barge.yaml ${CMAKE_CURRENT_BINARY_DIR}/report-capsizing 10
                 "capsizes" "sinks" "Findings to note")
set_tests_properties(report.browser.box-barge report.browser.capsizing PROPERTIES LABELS report TIMEOUT 300)
# Hostile names: markup, gnuplot and shell syntax in every name (the report escapes them and runs nothing).
add_test(NAME report.hostile_names
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/hostile_names_test.sh $<TARGET_FILE:floodline>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/hostile ${CMAKE_CURRENT_BINARY_DIR}/hostile-names)
set_tests_properties(report.hostile_names PROPERTIES LABELS report TIMEOUT 300)

# The IS Code weather criterion worked by hand, independently of floodline's code, on the cargo ship's
# load cases and the wall-sided box (docs/roll-damping.md); Debian's python3 with python3-yaml.
foreach(case IN ITEMS "cargo.DS;${ex}/cargo-ship/ship.yaml;DS" "cargo.DL;${ex}/cargo-ship/ship.yaml;DL"
                      "box.LC;${CMAKE_CURRENT_SOURCE_DIR}/data/weather/box.yaml;LC")
  list(GET case 0 name)
  list(GET case 1 file)
  list(GET case 2 lc)
  add_test(NAME regression.weather_by_hand.${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/regression/weather_by_hand.py
                   $<TARGET_FILE:floodline> ${file} ${lc})
  set_tests_properties(regression.weather_by_hand.${name} PROPERTIES LABELS regression)
endforeach()

if(FLOODLINE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# find_package(floodline) from an installed tree works for a library user (fmt's find-package-test).
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${CMAKE_CURRENT_BINARY_DIR}/package-prefix)
add_test(NAME package.consumer
         COMMAND ${CMAKE_CTEST_COMMAND} --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/package
                 ${CMAKE_CURRENT_BINARY_DIR}/package-consumer --build-generator Ninja
                 --build-options -DCMAKE_PREFIX_PATH=${CMAKE_CURRENT_BINARY_DIR}/package-prefix
                                 -DFLOODLINE_EXAMPLES=${PROJECT_SOURCE_DIR}/examples
                 --test-command consumer)
set_tests_properties(package.install PROPERTIES LABELS unit FIXTURES_SETUP floodline_package)
set_tests_properties(package.consumer PROPERTIES LABELS unit FIXTURES_REQUIRED floodline_package)

# The installed Python package: Debian's python3 imports it from PREFIX/lib/python3.X/dist-packages.
if(TARGET floodline_python)
  add_test(NAME package.python
           COMMAND ${Python_EXECUTABLE} -c
                   "import floodline, sys; s = floodline.load_ship(sys.argv[1]); print(floodline.index(s).attained_index); assert floodline.__file__.startswith(sys.argv[2]), floodline.__file__"
                   ${PROJECT_SOURCE_DIR}/examples/box-barge/ship.yaml ${CMAKE_CURRENT_BINARY_DIR}/package-prefix)
  set_tests_properties(package.python PROPERTIES LABELS unit FIXTURES_REQUIRED floodline_package
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/package-prefix/${FLOODLINE_PYTHON_INSTALL_DIR}")
endif()
