lp_add_test(test_plugin LABELS unit SOURCES plugin_test.cpp)
# A plugin built against a different core ABI, in its own folder: the loader must refuse it.
add_library(stale_abi_plugin MODULE stale_abi_plugin.cpp)
target_link_libraries(stale_abi_plugin PRIVATE lightpath-core)
set_target_properties(stale_abi_plugin PROPERTIES PREFIX "" OUTPUT_NAME staleabi
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins)
add_dependencies(test_plugin stale_abi_plugin lightpath)
target_compile_definitions(test_plugin PRIVATE LIGHTPATH_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test-plugins")
