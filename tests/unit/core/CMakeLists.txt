lp_add_test(test_core LABELS unit SOURCES sampler_test.cpp shape_sampling_test.cpp film_test.cpp ray_offset_test.cpp
  textured_light_samples_test.cpp sample_interaction_test.cpp thin_layers_test.cpp)
