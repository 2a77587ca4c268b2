lp_add_test(test_properties LABELS unit SOURCES properties_test.cpp)
