# libFuzzer targets of the input loaders (built with -DLIGHTPATH_FUZZ=ON, clang only; see
# docs/robustness.md). Each is also a ctest case labelled "fuzz" that runs it for
# LIGHTPATH_FUZZ_SECONDS on a fresh corpus (run_fuzzer.sh).
set(LIGHTPATH_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test runs its target")

function(lp_add_fuzzer target)
  add_executable(fuzz_${target} ${ARGN})
  target_link_libraries(fuzz_${target} PRIVATE lightpath-core)
  target_include_directories(fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  get_property(plugins GLOBAL PROPERTY LIGHTPATH_PLUGINS)
  if(plugins)
    add_dependencies(fuzz_${target} ${plugins})
  endif()
  add_test(NAME Fuzz.${target}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${target}> ${target}
            ${LIGHTPATH_FUZZ_SECONDS} ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
  math(EXPR timeout "${LIGHTPATH_FUZZ_SECONDS} * 2 + 120")
  set_tests_properties(Fuzz.${target} PROPERTIES LABELS fuzz TIMEOUT ${timeout} COST 500)
endfunction()

lp_add_fuzzer(scene_xml fuzz_scene_xml.cpp)
lp_add_fuzzer(bitmap fuzz_bitmap.cpp)
foreach(format obj ply serialized)
  lp_add_fuzzer(${format} fuzz_mesh_file.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE FUZZ_MESH_TYPE="${format}")
endforeach()
