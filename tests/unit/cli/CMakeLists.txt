lp_add_test(test_cli LABELS unit SOURCES cli_test.cpp)
add_dependencies(test_cli lightpath)
