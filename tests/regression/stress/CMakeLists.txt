# Numerical stress: scenes at extreme scales and with tiny lights against their ordinary
# versions (issue of hostile input and numerical stress).
lp_add_test(test_numerical_stress LABELS regression SOURCES scaled_scene_test.cpp material_sweep_test.cpp)
