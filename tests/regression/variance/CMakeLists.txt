# Per-pixel variance of every integrator at a fixed sample count, against recorded values.
lp_add_test(variance_test LABELS regression SOURCES variance_test.cpp)
