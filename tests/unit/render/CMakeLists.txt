# The render loop and what it feeds: filters, invalid-sample handling, time limits, light
# selection, the path tracer's hideEmitters, and the command line's output options.
lp_add_test(test_render LABELS unit SOURCES
  filter_test.cpp invalid_samples_test.cpp renderer_test.cpp hide_emitters_test.cpp light_selection_test.cpp)
lp_add_test(test_render_cli LABELS unit SOURCES cli_output_test.cpp)
add_dependencies(test_render_cli lightpath)
