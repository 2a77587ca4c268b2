# Statistical tests of the microfacet BSDFs (roughconductor, roughdielectric, roughplastic), the
# microfacet distributions and roughplastic's rough-transmittance tables.
set(ROUGH_STAT_COMMON ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp)
lp_add_test(stat_bsdf_rough LABELS stat TIMEOUT 600 SOURCES
  ${ROUGH_STAT_COMMON}
  microfacet_test.cpp
  rough_sampling_test.cpp
  rough_energy_test.cpp
  rough_transmittance_test.cpp)
# The microfacet BSDFs against Walter et al. 2007 written out in the test (point values, albedos
# by quadrature, the Phong excess bound, roughplastic's GGX diffuse transmittance by Monte Carlo).
lp_add_test(stat_rough_reference LABELS stat TIMEOUT 120 SOURCES
  ${ROUGH_STAT_COMMON}
  microfacet_point_values_test.cpp
  rough_albedo_quadrature_test.cpp
  ggx_interior_transmittance_test.cpp)
# The chi-square test's power on narrow lobes with lobe-aligned cells.
lp_add_test(stat_chi2_power LABELS stat TIMEOUT 120 SOURCES
  ${ROUGH_STAT_COMMON}
  chi2_power_test.cpp)
