# pcbpt as a whole: the uniform share against a scene built to break it, inner paths against
# bdpt's, the furnace with extreme settings, determinism, and its parameter errors.
lp_add_test(pcbpt_integrator_test LABELS regression SOURCES pcbpt_test.cpp
  ${CMAKE_SOURCE_DIR}/tests/regression/bdpt/render_helpers.cpp)
target_include_directories(pcbpt_integrator_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/regression/bdpt)
