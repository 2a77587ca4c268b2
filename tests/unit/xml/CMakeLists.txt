lp_add_test(test_xml LABELS unit SOURCES
  xml_structure_test.cpp
  xml_values_test.cpp
  xml_color_test.cpp
  xml_transform_test.cpp
  xml_errors_test.cpp
  xml_include_test.cpp
  xml_shared_scenes_test.cpp)
