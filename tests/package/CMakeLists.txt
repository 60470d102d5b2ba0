# A library user's project: find_package(floodline) from an installed tree, link the façade, compute an index.
cmake_minimum_required(VERSION 3.22)
project(floodline_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(floodline REQUIRED)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE floodline::floodline)
target_compile_definitions(consumer PRIVATE FLOODLINE_EXAMPLES="${FLOODLINE_EXAMPLES}")
