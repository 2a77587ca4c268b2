# Statistical tests of the BSDF plugins: chi-square of sample() against pdf(), sample weights,
# energy and reciprocity. The plugins are loaded from <build>/plugins like in a render.
set(BSDF_STAT_COMMON ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp)
lp_add_test(stat_bsdf_smooth LABELS stat TIMEOUT 300 SOURCES
  ${BSDF_STAT_COMMON}
  test_chi2_self.cpp
  test_fresnel.cpp
  test_diffuse.cpp
  test_delta.cpp
  test_plastic_roughdiffuse.cpp
  test_mask_bumpmap.cpp
  test_energy_conservation.cpp)
