# Renders of every shared bench scene against Mitsuba 0.6's independent references
# (../shared/references), one ctest per (integrator, scene).
lp_add_test(test_references LABELS slow TIMEOUT 1800 COST 1000 SOURCES reference_test.cpp)
# The two veach-bidir pixels the bias test cannot judge at test spp, checked by quadrature.
lp_add_test(test_veach_bidir_highlight LABELS regression SOURCES highlight_test.cpp)
