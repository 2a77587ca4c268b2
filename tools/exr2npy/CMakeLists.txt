add_executable(exr2npy main.cpp)
target_link_libraries(exr2npy PRIVATE lightpath-core)
