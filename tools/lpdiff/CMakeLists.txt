add_executable(lpdiff main.cpp report.cpp)
target_link_libraries(lpdiff PRIVATE lightpath-metrics Boost::program_options)
