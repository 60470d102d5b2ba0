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
  hull/mesh_test.cpp)
target_link_libraries(test_hull PRIVATE floodline::hull floodline_test_support GTest::gtest_main floodline_warnings)
gtest_discover_tests(test_hull PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_compartments compartments/flooding_test.cpp)
target_link_libraries(test_compartments PRIVATE floodline::compartments floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_compartments PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_regulations regulations/solas_b1_test.cpp regulations/index_test.cpp)
target_link_libraries(test_regulations PRIVATE floodline::regulations floodline_test_support GTest::gtest_main
                      floodline_warnings)
gtest_discover_tests(test_regulations PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(test_engine
  engine/ship_file_test.cpp
  engine/cli_test.cpp)
target_link_libraries(test_engine PRIVATE floodline::engine floodline_test_support GTest::gtest_main
                      nlohmann_json::nlohmann_json floodline_warnings)
target_compile_definitions(test_engine PRIVATE
  FLOODLINE_EXE="$<TARGET_FILE:floodline>"
  FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(test_engine floodline)
gtest_discover_tests(test_engine PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Every example ship runs through the command line (examples double as documentation).
file(GLOB example_ships ${PROJECT_SOURCE_DIR}/examples/*/ship.yaml)
foreach(ship ${example_ships})
  get_filename_component(dir ${ship} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  add_test(NAME example.${name}.hydrostatics COMMAND floodline hydrostatics ${ship} --drafts 1:1:5 --json)
  add_test(NAME example.${name}.gz COMMAND floodline gz ${ship} --loadcase LC --heel 0:5:80 --json)
  set_tests_properties(example.${name}.hydrostatics example.${name}.gz PROPERTIES LABELS example)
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
                 --test-command consumer)
set_tests_properties(package.install PROPERTIES LABELS unit FIXTURES_SETUP floodline_package)
set_tests_properties(package.consumer PROPERTIES LABELS unit FIXTURES_REQUIRED floodline_package)
