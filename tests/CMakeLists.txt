find_package(GTest REQUIRED)
include(GoogleTest)

# Test fixtures shared by the suites (hull builders, temporary files).
add_library(floodline_test_support INTERFACE)
target_include_directories(floodline_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)

add_executable(test_hull
  hull/box_barge_test.cpp
  hull/wigley_test.cpp
  hull/properties_test.cpp
  hull/equilibrium_test.cpp
  hull/mesh_test.cpp
  hull/parametric_test.cpp)
target_link_libraries(test_hull PRIVATE floodline::hull floodline_test_support GTest::gtest_main floodline_warnings)
gtest_discover_tests(test_hull PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_compartments compartments/flooding_test.cpp compartments/progressive_test.cpp
                                 compartments/progressive_floating_test.cpp)
target_link_libraries(test_compartments PRIVATE floodline::compartments floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_compartments PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_regulations regulations/solas_b1_test.cpp regulations/index_test.cpp regulations/intact_test.cpp
                                regulations/intermediate_test.cpp)
target_link_libraries(test_regulations PRIVATE floodline::regulations floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_regulations PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

find_package(GSL REQUIRED)  # test-only oracle: Mathieu characteristic values
add_executable(test_engine
  engine/ship_file_test.cpp
  engine/cli_test.cpp
  engine/dynamics_test.cpp
  engine/nonlinear_test.cpp
  engine/calibration_test.cpp)
target_link_libraries(test_engine PRIVATE floodline::engine floodline_test_support GTest::gtest_main
                      nlohmann_json::nlohmann_json GSL::gsl floodline_warnings)
target_compile_definitions(test_engine PRIVATE
  FLOODLINE_EXE="$<TARGET_FILE:floodline>"
  FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FLOODLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(test_engine floodline)
gtest_discover_tests(test_engine PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The reference study reproduced by the reconstructed Ro-Ro ship (label regression).
add_executable(test_regression regression/reference_study_test.cpp)
target_link_libraries(test_regression PRIVATE floodline::engine floodline_test_support GTest::gtest_main
                      floodline_warnings)
target_compile_definitions(test_regression PRIVATE
  FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples"
  FLOODLINE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(test_regression PROPERTIES LABELS regression DISCOVERY_TIMEOUT 60)

add_executable(test_dynamics_slow engine/lyapunov_slow_test.cpp)
target_link_libraries(test_dynamics_slow PRIVATE floodline::engine floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_dynamics_slow PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)

# Every example ship runs through the command line (examples double as documentation).
set(ex ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME example.box-barge.hydrostatics COMMAND floodline hydrostatics ${ex}/box-barge/ship.yaml --drafts 1:1:9 --json)
add_test(NAME example.box-barge.gz COMMAND floodline gz ${ex}/box-barge/ship.yaml --loadcase LC --heel 0:5:80 --json)
add_test(NAME example.box-barge.damage COMMAND floodline damage ${ex}/box-barge/ship.yaml --loadcase LC --all --json)
add_test(NAME example.box-barge.index COMMAND floodline index ${ex}/box-barge/ship.yaml --json)
add_test(NAME example.wigley.hydrostatics COMMAND floodline hydrostatics ${ex}/wigley/ship.yaml --drafts 1:0.5:9 --json)
add_test(NAME example.wigley.gz COMMAND floodline gz ${ex}/wigley/ship.yaml --loadcase LC --heel 0:2:80 --json)
add_test(NAME example.cargo-ship.loadcase COMMAND floodline loadcase ${ex}/cargo-ship/ship.yaml --loadcase DP --json)
add_test(NAME example.cargo-ship.damage COMMAND floodline damage ${ex}/cargo-ship/ship.yaml --loadcase DS --all --json)
add_test(NAME example.cargo-ship.index COMMAND floodline index ${ex}/cargo-ship/ship.yaml --json)
add_test(NAME example.ro-ro.loadcase COMMAND floodline loadcase ${ex}/ro-ro/ship.yaml --loadcase TABLE2 --json)
add_test(NAME example.ro-ro.gz COMMAND floodline gz ${ex}/ro-ro/ship.yaml --loadcase TABLE2 --heel 0:5:80 --json)
set_tests_properties(example.box-barge.hydrostatics example.box-barge.gz example.box-barge.damage example.box-barge.index
                     example.wigley.hydrostatics example.wigley.gz example.cargo-ship.loadcase example.cargo-ship.damage
                                          example.cargo-ship.index example.ro-ro.loadcase example.ro-ro.gz PROPERTIES LABELS example)

# The report in headless Chromium: no console errors, every figure displayed, a screenshot (tests/report).
add_test(NAME report.browser.box-barge
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:floodline> ${ex}/box-barge/ship.yaml
                 ${CMAKE_CURRENT_BINARY_DIR}/report-box-barge 12 "Intact stability" "passes" "Poincaré map" "Every damage case")
add_test(NAME report.browser.capsizing
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.sh $<TARGET_FILE:floodline>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/report/capsizing-barge.yaml ${CMAKE_CURRENT_BINARY_DIR}/report-capsizing 10
                 "capsizes" "sinks" "Findings to note")
set_tests_properties(report.browser.box-barge report.browser.capsizing PROPERTIES LABELS report TIMEOUT 300)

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
                 --test-command consumer)
set_tests_properties(package.install PROPERTIES LABELS unit FIXTURES_SETUP floodline_package)
set_tests_properties(package.consumer PROPERTIES LABELS unit FIXTURES_REQUIRED floodline_package)
