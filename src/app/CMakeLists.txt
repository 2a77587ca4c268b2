add_executable(lightpath main.cpp options.cpp)
target_link_libraries(lightpath PRIVATE lightpath-core Boost::program_options)
get_property(plugins GLOBAL PROPERTY LIGHTPATH_PLUGINS)
add_dependencies(lightpath ${plugins})
