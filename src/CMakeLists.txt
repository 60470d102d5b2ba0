# The targets above the numeric layers (docs/architecture.md): dynamics, engine, io, report, the façade
# header and the floodline program. (src/base, below hull, is added from the top level first.)
add_subdirectory(dynamics)
add_subdirectory(engine)
add_subdirectory(io)
add_subdirectory(report)

# floodline::floodline — the façade for library users: floodline/floodline.hpp and every library target.
add_library(floodline_facade INTERFACE)
add_library(floodline::floodline ALIAS floodline_facade)
set_target_properties(floodline_facade PROPERTIES EXPORT_NAME floodline)
target_include_directories(floodline_facade INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(floodline_facade INTERFACE floodline::report)
install(TARGETS floodline_facade EXPORT floodlineTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_subdirectory(cli)
