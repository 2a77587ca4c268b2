lp_add_test(test_path_analytic LABELS regression SOURCES furnace_test.cpp determinism_test.cpp)
lp_add_test(test_path_reference LABELS regression TIMEOUT 1500 SOURCES cornell_reference_test.cpp)
