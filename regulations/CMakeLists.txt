# floodline::regulations — SOLAS II-1 Part B-1 (R, p, r, v, s, A) and damage-case generation.
# The layer's code arrives with the SOLAS issue; the target fixes the layer order in the build now.
add_library(floodline_regulations INTERFACE)
add_library(floodline::regulations ALIAS floodline_regulations)
set_target_properties(floodline_regulations PROPERTIES EXPORT_NAME regulations)
target_link_libraries(floodline_regulations INTERFACE floodline::compartments)
install(TARGETS floodline_regulations EXPORT floodlineTargets)
