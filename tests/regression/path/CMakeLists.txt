lp_add_test(path_determinism_test LABELS regression SOURCES determinism_test.cpp)
lp_add_test(test_path_reference LABELS regression TIMEOUT 1500 SOURCES cornell_reference_test.cpp)
# common/render.h loads scenes as the command line does and runs the bias test.
target_link_libraries(test_path_analytic PRIVATE lightpath-app-lib lightpath-metrics)
target_link_libraries(test_path_reference PRIVATE lightpath-app-lib lightpath-metrics)
