lp_add_test(path_determinism_test LABELS regression SOURCES determinism_test.cpp)
lp_add_test(test_path_reference LABELS regression TIMEOUT 1500 COST 50 SOURCES cornell_reference_test.cpp)
