lp_add_test(bidir_mis_test LABELS unit SOURCES mis_test.cpp)
lp_add_test(bidir_path_weights_test LABELS unit SOURCES path_weights_test.cpp)
lp_add_test(bidir_strategy_counts_test LABELS unit SOURCES strategy_counts_test.cpp)
