lp_add_test(test_transform LABELS unit SOURCES transform_test.cpp)
