# The core's folders include only downwards; the layer order is written in the checker.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME CoreLayers.IncludesOnlyPointDownwards
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_core_layers.py ${CMAKE_SOURCE_DIR}/src/core)
set_tests_properties(CoreLayers.IncludesOnlyPointDownwards PROPERTIES LABELS unit TIMEOUT 60)
