# Statistical tests of the BSDF plugins: chi-square of sample() against pdf(), sample weights,
# energy and reciprocity. The plugins are loaded from <build>/plugins like in a render.
set(BSDF_STAT_COMMON ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp)
lp_add_test(stat_bsdf_smooth LABELS stat TIMEOUT 300 SOURCES
  ${BSDF_STAT_COMMON}
  chi2_self_test.cpp
  fresnel_test.cpp
  diffuse_test.cpp
  delta_test.cpp
  plastic_roughdiffuse_test.cpp
  mask_bumpmap_test.cpp
  energy_conservation_test.cpp)
# The adjoint BSDF with shading normals, for every plugin, at a hit with a tilted geometric normal.
lp_add_test(stat_bsdf_shading_normals LABELS stat TIMEOUT 120 SOURCES
  ${BSDF_STAT_COMMON}
  shading_normal_adjoint_test.cpp)
# roughdiffuse against Oren and Nayar's formulas, and its albedo bound derived.
lp_add_test(stat_bsdf_oren_nayar LABELS stat TIMEOUT 120 SOURCES
  ${BSDF_STAT_COMMON}
  oren_nayar_albedo_test.cpp)
