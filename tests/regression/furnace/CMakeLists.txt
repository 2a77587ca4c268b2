# The analytic furnace (scenes/furnace) for every integrator of tests/common/integrators.h, with
# the independent sampler (furnace_test) and with sobol (sobol_furnace_test).
lp_add_test(furnace_test LABELS regression SOURCES furnace_test.cpp)
lp_add_test(sobol_furnace_test LABELS regression SOURCES sobol_furnace_test.cpp)
