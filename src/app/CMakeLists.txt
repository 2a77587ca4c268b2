# The command line's scene setup (overrides, default integrator) is a library of its own so
# that tests can load scenes the way `lightpath` does.
add_library(lightpath-app-lib STATIC overrides.cpp)
target_link_libraries(lightpath-app-lib PUBLIC lightpath-core)
add_executable(lightpath main.cpp options.cpp outputs.cpp)
target_link_libraries(lightpath PRIVATE lightpath-app-lib Boost::program_options)
get_property(plugins GLOBAL PROPERTY LIGHTPATH_PLUGINS)
add_dependencies(lightpath ${plugins})
