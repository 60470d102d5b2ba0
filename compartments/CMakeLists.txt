# floodline::compartments — rooms and tanks carved from the hull, loading conditions and flooding.
# The layer's code arrives with the compartments issue; the target exists now so that the layer order
# hull <- compartments <- regulations <- engine is fixed in the build from the start.
add_library(floodline_compartments INTERFACE)
add_library(floodline::compartments ALIAS floodline_compartments)
set_target_properties(floodline_compartments PROPERTIES EXPORT_NAME compartments)
target_link_libraries(floodline_compartments INTERFACE floodline::hull)
install(TARGETS floodline_compartments EXPORT floodlineTargets)
