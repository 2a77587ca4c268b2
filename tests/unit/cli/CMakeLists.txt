lp_add_test(test_cli LABELS unit SOURCES cli_test.cpp)
add_dependencies(test_cli lightpath)
lp_add_test(test_hostile_input LABELS unit SOURCES hostile_input_test.cpp)
add_dependencies(test_hostile_input lightpath)
