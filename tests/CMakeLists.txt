# lp_add_test(<name> LABELS <label> SOURCES <files...> [TIMEOUT s] [COST c]): one GoogleTest
# executable; each TEST becomes a ctest case with ONE label: unit, stat, regression, or slow (long
# regression renders). (gtest_discover_tests cannot pass a list-valued property through.) COST:
# ctest -j starts the costliest tests first, so that the minutes-long renders do not start last
# while the other core idles (a fresh clone has no timings of its own yet); default 0.
include(GoogleTest)
function(lp_add_test name)
  cmake_parse_arguments(T "" "TIMEOUT;COST" "LABELS;SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  # Every test may load scenes as the command line does (app overrides) and compare images.
  target_link_libraries(${name} PRIVATE lightpath-core lightpath-app-lib lightpath-metrics GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    LIGHTPATH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" LIGHTPATH_BINARY_DIR="${CMAKE_BINARY_DIR}")
  get_property(plugins GLOBAL PROPERTY LIGHTPATH_PLUGINS)
  if(plugins)
    add_dependencies(${name} ${plugins})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT} COST ${T_COST}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# lp_add_test_folders(): adds every subfolder of the current folder that has a CMakeLists.txt;
# each is one group of tests. The glob is on the CMakeLists.txt files themselves and re-checked at
# every build (CONFIGURE_DEPENDS), so a new test folder is built and run without re-running cmake
# by hand, also when its CMakeLists.txt is written after the folder.
# Folder names given as arguments are left out.
function(lp_add_test_folders)
  file(GLOB lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
  foreach(cmakelists ${lists})
    get_filename_component(folder ${cmakelists} DIRECTORY)
    get_filename_component(folder_name ${folder} NAME)
    if(NOT folder_name IN_LIST ARGN)
      add_subdirectory(${folder})
    endif()
  endforeach()
endfunction()

# The sanitizer build (LIGHTPATH_SANITIZE) runs the unit and stat tests: the regression renders
# are minutes long already without the sanitizers' 2-3x. The fuzz targets need clang's libFuzzer
# (LIGHTPATH_FUZZ).
set(skipped_test_folders)
if(LIGHTPATH_SANITIZE)
  list(APPEND skipped_test_folders regression)
endif()
if(NOT LIGHTPATH_FUZZ)
  list(APPEND skipped_test_folders fuzz)
endif()
lp_add_test_folders(${skipped_test_folders})
