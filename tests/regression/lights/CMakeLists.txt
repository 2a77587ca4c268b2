# Every emitter type but `area` (the furnace's) end to end against a closed form, for every
# integrator of tests/common/integrators.h.
lp_add_test(analytic_lights_test LABELS regression SOURCES analytic_lights_test.cpp)
