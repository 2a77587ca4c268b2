# Unit tests of the bitmap, checkerboard and scale textures.
lp_add_test(test_texture LABELS unit SOURCES
  bitmap_test.cpp
  procedural_test.cpp
  jpeg_writer.cpp)
# The truncated-JPEG test writes its JPEG with stb_image_write.
target_include_directories(test_texture PRIVATE ${STB_INCLUDE_DIR})
# stb_image_write's JPEG encoder shifts negative ints left (undefined before C++20, meant as a
# multiplication); that third-party code is exempt from that one check of the sanitizer build.
if(LIGHTPATH_SANITIZE)
  set_source_files_properties(jpeg_writer.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=shift-base)
endif()
