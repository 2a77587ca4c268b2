# The renderer core: one shared library. Sources are listed by folder so each module stays visible.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lightpath-core SHARED ${CORE_SOURCES})
target_include_directories(lightpath-core PUBLIC
  ${CMAKE_SOURCE_DIR}/src ${GLM_INCLUDE_DIR} ${NANOFLANN_INCLUDE_DIR})
target_include_directories(lightpath-core PRIVATE ${STB_INCLUDE_DIR})
target_compile_definitions(lightpath-core PUBLIC GLM_FORCE_XYZW_ONLY GLM_FORCE_CTOR_INIT
  LIGHTPATH_VERSION="${PROJECT_VERSION}")
target_link_libraries(lightpath-core
  PUBLIC TBB::tbb
  PRIVATE embree OpenEXR::OpenEXR pugixml::pugixml ZLIB::ZLIB tinyobjloader::tinyobjloader JPEG::JPEG ${CMAKE_DL_LIBS})
target_compile_definitions(lightpath-core PRIVATE LIGHTPATH_DEFAULT_PLUGIN_DIR="${LIGHTPATH_PLUGIN_DIR}")
set_target_properties(lightpath-core PROPERTIES INTERPROCEDURAL_OPTIMIZATION ${LIGHTPATH_IPO})
if(LIGHTPATH_IPO AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(lightpath-core PRIVATE -fno-semantic-interposition)
endif()
