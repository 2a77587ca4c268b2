lp_add_test(test_mesh LABELS unit SOURCES
  obj_test.cpp ply_test.cpp serialized_test.cpp normals_test.cpp truncation_test.cpp shared_models_test.cpp
  file_cache_test.cpp)
# The serialized tests write their files with zlib directly.
target_link_libraries(test_mesh PRIVATE ZLIB::ZLIB)
