lp_add_test(cache_record_index_test LABELS unit SOURCES record_index_test.cpp)
lp_add_test(cache_cdf_table_test LABELS unit SOURCES cdf_table_test.cpp)
