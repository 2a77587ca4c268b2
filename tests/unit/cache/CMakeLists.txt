lp_add_test(cache_record_index_test LABELS unit SOURCES record_index_test.cpp)
lp_add_test(cache_cdf_table_test LABELS unit SOURCES cdf_table_test.cpp)
# pcbpt's pilot tally is part of the plugin; the test compiles the plugin sources it needs.
lp_add_test(cache_pilot_tally_test LABELS unit SOURCES pilot_tally_test.cpp
            ${CMAKE_SOURCE_DIR}/src/plugins/integrators/pcbpt/pilot.cpp
            ${CMAKE_SOURCE_DIR}/src/plugins/integrators/pcbpt/cache_connections.cpp)
target_include_directories(cache_pilot_tally_test PRIVATE ${CMAKE_SOURCE_DIR}/src/plugins/integrators/pcbpt)
