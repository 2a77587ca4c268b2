add_executable(lpdiff main.cpp report.cpp)
target_link_libraries(lpdiff PRIVATE lightpath-core Boost::program_options)
