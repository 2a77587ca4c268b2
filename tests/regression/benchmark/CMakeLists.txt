# The equal-time benchmark's --quick run (tools/bench/equal_time.py): its files appear and its
# numbers are finite and positive. No timing is asserted.
lp_add_test(equal_time_quick_test LABELS regression SOURCES equal_time_quick_test.cpp TIMEOUT 900 COST 100)
add_dependencies(equal_time_quick_test lightpath exr2npy)
