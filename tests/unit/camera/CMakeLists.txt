# The perspective sensor: field-of-view axes, image orientation, importance and clipping.
lp_add_test(test_camera LABELS unit SOURCES camera_test.cpp)
