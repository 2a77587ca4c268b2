# Image metrics and the bias test: for lpdiff and the tests, not part of the renderer core.
add_library(lightpath-metrics STATIC compare.cpp bias_test.cpp block_test.cpp)
target_link_libraries(lightpath-metrics PUBLIC lightpath-core)
