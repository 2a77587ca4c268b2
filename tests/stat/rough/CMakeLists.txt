# Statistical tests of the microfacet BSDFs (roughconductor, roughdielectric, roughplastic), the
# microfacet distributions and roughplastic's rough-transmittance tables.
set(ROUGH_STAT_COMMON ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp)
lp_add_test(stat_bsdf_rough LABELS stat TIMEOUT 600 SOURCES
  ${ROUGH_STAT_COMMON}
  test_microfacet.cpp
  test_rough_sampling.cpp
  test_rough_energy.cpp
  test_rough_transmittance.cpp)
