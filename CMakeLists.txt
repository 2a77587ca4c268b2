cmake_minimum_required(VERSION 3.18)
project(lightpath VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 rather than -O2: 0-3% less CPU (bdpt Cornell box 0.997, path 0.974, bdpt veach-ajar 0.968,
# medians of 7 pairs in turn), the same images bit for bit.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# Never contract a * b + c into one fused instruction: with FMA the result would depend on the
# processor the code was compiled for, and an image (or the ranks of one mpirun on different
# machines) would no longer be the same bit for bit. Without contraction the instruction set
# only changes speed: IEEE operations round alike in every vector width.
add_compile_options(-ffp-contract=off)
# The building machine's instruction set (users build from source): 1-3% less CPU (bdpt Cornell
# box 0.974, path veach-mis 0.986 wall, medians of 7 pairs in turn), images the same bit for bit
# as the portable build's (docs/performance.md). -DLIGHTPATH_NATIVE=OFF builds for any x86-64.
option(LIGHTPATH_NATIVE "Compile for the building machine's processor (-march=native)" ON)
if(LIGHTPATH_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native LIGHTPATH_HAS_MARCH_NATIVE)
  if(LIGHTPATH_HAS_MARCH_NATIVE)
    add_compile_options(-march=native)
  endif()
endif()

# The sanitizer build of CI (tools/run-tests.sh): AddressSanitizer and UndefinedBehaviorSanitizer
# everywhere, any report fatal. LIGHTPATH_FUZZ adds libFuzzer's coverage instrumentation and the
# fuzz targets of tests/fuzz; it needs clang and implies the sanitizers.
option(LIGHTPATH_SANITIZE "Build with ASan and UBSan (unit and stat tests only)" OFF)
option(LIGHTPATH_FUZZ "Build the libFuzzer targets (clang; implies LIGHTPATH_SANITIZE)" OFF)
if(LIGHTPATH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LIGHTPATH_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14 CC=clang-14")
  endif()
  set(LIGHTPATH_SANITIZE ON CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(LIGHTPATH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Link-time optimisation of the renderer (the core library and the plugins) in
# release builds, and calls inside the core library that need not go through its procedure
# linkage table (-fno-semantic-interposition: nothing interposes the core's functions).
# Measured side by side: bdpt 4-6% less CPU, path 1-2%, images the same bit for bit
# (docs/performance.md). Not for the tests (their link time), the sanitizer and fuzz builds.
option(LIGHTPATH_LTO "Link-time optimisation of release builds" ON)
set(LIGHTPATH_IPO OFF)
if(LIGHTPATH_LTO AND NOT LIGHTPATH_SANITIZE AND CMAKE_BUILD_TYPE STREQUAL "Release")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT LIGHTPATH_IPO_OK OUTPUT LIGHTPATH_IPO_WHY LANGUAGES CXX)
  if(LIGHTPATH_IPO_OK)
    set(LIGHTPATH_IPO ON)
  else()
    message(STATUS "lightpath: no link-time optimisation (${LIGHTPATH_IPO_WHY})")
  endif()
endif()

# Every dependency is a Debian 12 package; nothing is downloaded at build time.
find_package(embree 3 REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(JPEG REQUIRED)  # libjpeg-turbo: JPEG textures (stb_image reads PNG and HDR)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_path(GLM_INCLUDE_DIR glm/glm.hpp REQUIRED)
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)

# Distributed rendering (docs/distributed.md): `mpirun -np N lightpath scene.xml`. Without MPI
# the same binary renders on one process only; a plain run never initialises MPI either way.
option(LIGHTPATH_MPI "Build with MPI for distributed rendering (Debian: libopenmpi-dev)" ON)
set(LIGHTPATH_HAVE_MPI OFF)
if(LIGHTPATH_MPI)
  find_package(MPI COMPONENTS C)
  if(MPI_C_FOUND)
    set(LIGHTPATH_HAVE_MPI ON)
    message(STATUS "lightpath: MPI found (${MPI_C_LIBRARY_VERSION_STRING}); distributed rendering on")
  else()
    message(STATUS "lightpath: no MPI found; building without distributed rendering "
                   "(tools/install-deps.sh installs libopenmpi-dev)")
  endif()
else()
  message(STATUS "lightpath: LIGHTPATH_MPI=OFF; building without distributed rendering")
endif()

set(LIGHTPATH_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# add_plugin(<name> <sources...>): one MODULE library named <name>.so in build/plugins/,
# loaded by the core on first use (src/core/plugin/registry.cpp).
function(add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE lightpath-core)
  set_target_properties(${name} PROPERTIES PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${LIGHTPATH_PLUGIN_DIR} INTERPROCEDURAL_OPTIMIZATION ${LIGHTPATH_IPO})
  set_property(GLOBAL APPEND PROPERTY LIGHTPATH_PLUGINS ${name})
endfunction()

add_subdirectory(src/core)
add_subdirectory(src/metrics)
add_subdirectory(src/plugins)
add_subdirectory(src/app)
add_subdirectory(tools)

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
