# The command line's scene setup (overrides, default integrator) is a library of its own so
# that tests can load scenes the way `lightpath` does.
add_library(lightpath-app-lib STATIC overrides.cpp)
target_link_libraries(lightpath-app-lib PUBLIC lightpath-core)
# distributed/: joining the ranks of an MPI render (mpi_group.cpp is the one file that calls MPI;
# solo_join.cpp stands in for it in a build without MPI).
add_executable(lightpath main.cpp options.cpp outputs.cpp distributed/agreement.cpp distributed/launch.cpp)
target_link_libraries(lightpath PRIVATE lightpath-app-lib Boost::program_options)
if(LIGHTPATH_HAVE_MPI)
  target_sources(lightpath PRIVATE distributed/mpi_group.cpp)
  target_link_libraries(lightpath PRIVATE MPI::MPI_C)
else()
  target_sources(lightpath PRIVATE distributed/solo_join.cpp)
endif()
get_property(plugins GLOBAL PROPERTY LIGHTPATH_PLUGINS)
add_dependencies(lightpath ${plugins})
