# Slow tests carry the single label `slow`: lp_add_test passes LABELS through
# gtest_discover_tests(PROPERTIES ...), which flattens a list, so a second label is lost.
lp_add_test(bdpt_integrator_test LABELS regression SOURCES integrator_test.cpp render_helpers.cpp)
lp_add_test(bdpt_path_agreement_test LABELS slow TIMEOUT 1800 COST 100 SOURCES path_agreement_test.cpp render_helpers.cpp)
lp_add_test(bdpt_textured_light_test LABELS regression SOURCES textured_light_test.cpp)
