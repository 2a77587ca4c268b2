# Unit tests of the bitmap, checkerboard and scale textures.
lp_add_test(test_texture LABELS unit SOURCES
  bitmap_test.cpp
  procedural_test.cpp
  jpeg_writer.cpp)
# The truncated-JPEG test writes its JPEG with stb_image_write.
target_include_directories(test_texture PRIVATE ${STB_INCLUDE_DIR})
