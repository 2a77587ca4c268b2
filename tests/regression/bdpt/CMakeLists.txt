lp_add_test(bdpt_integrator_test LABELS regression SOURCES integrator_test.cpp render_helpers.cpp)
lp_add_test(bdpt_reference_test LABELS regression slow TIMEOUT 3600 SOURCES reference_test.cpp render_helpers.cpp)
lp_add_test(bdpt_path_agreement_test LABELS regression slow TIMEOUT 1800 SOURCES path_agreement_test.cpp render_helpers.cpp)
