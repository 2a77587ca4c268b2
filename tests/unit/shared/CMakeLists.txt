# LIGHTPATH_REQUIRE_SHARED: the probe is one test that needs ../shared (not a ctest case of its
# own); test_require_shared runs it with and without the folder and the variable, and checks
# that .ci/run sets the variable.
add_executable(lp_shared_probe shared_probe.cpp)
target_link_libraries(lp_shared_probe PRIVATE GTest::gtest_main)
target_include_directories(lp_shared_probe PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(lp_shared_probe PRIVATE
  LIGHTPATH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LIGHTPATH_BINARY_DIR="${CMAKE_BINARY_DIR}")

lp_add_test(test_require_shared LABELS unit SOURCES require_shared_test.cpp)
add_dependencies(test_require_shared lp_shared_probe)
target_compile_definitions(test_require_shared PRIVATE LP_SHARED_PROBE="$<TARGET_FILE:lp_shared_probe>")
