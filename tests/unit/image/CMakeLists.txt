lp_add_test(test_image LABELS unit SOURCES
  image_io_test.cpp image_write_test.cpp image_truncation_test.cpp compare_test.cpp bias_test_test.cpp block_test_test.cpp
  shared_references_test.cpp lpdiff_test.cpp stb_writer.cpp jpeg_decoder_test.cpp)
# compare_test and bias_test_test test lightpath-metrics; the tests write JPEG/HDR/half-float files
# with stb and OpenEXR directly, and run lpdiff.
target_include_directories(test_image PRIVATE ${STB_INCLUDE_DIR})
target_link_libraries(test_image PRIVATE OpenEXR::OpenEXR JPEG::JPEG)
add_dependencies(test_image lpdiff)
# stb_image_write's JPEG encoder shifts negative ints left (undefined before C++20, meant as a
# multiplication); that third-party code is exempt from that one check of the sanitizer build.
if(LIGHTPATH_SANITIZE)
  set_source_files_properties(stb_writer.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=shift-base)
endif()
