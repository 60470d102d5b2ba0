# floodline — the program: main.cpp, the shared command-line pieces, one file per command.
add_executable(floodline
  main.cpp
  common.cpp
  commands/hydrostatics.cpp
  commands/gz.cpp
  commands/kn.cpp
  commands/loadcase.cpp
  commands/damage.cpp
  commands/print_damage.cpp
  commands/flood.cpp
  commands/cases.cpp commands/compartments.cpp
  commands/index.cpp
  commands/gm_table.cpp
  commands/calibrate.cpp
  commands/report.cpp
  commands/roll.cpp
  commands/roll_models.cpp)
target_link_libraries(floodline PRIVATE floodline::report CLI11::CLI11 fmt::fmt floodline_warnings)
install(TARGETS floodline)
# build/src/floodline, where the README, the scripts and users' own scripts have always found it.
set_target_properties(floodline PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src)
