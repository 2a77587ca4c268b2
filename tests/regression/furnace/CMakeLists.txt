# The analytic furnace (scenes/furnace) for every integrator of tests/common/integrators.h.
lp_add_test(furnace_test LABELS regression SOURCES furnace_test.cpp)
