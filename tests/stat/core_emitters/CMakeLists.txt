# Statistical tests of the area and point emitters: chi-square of sampleDirect() and
# sampleRay() directions against their densities, sample weights, power.
lp_add_test(stat_core_emitters LABELS stat TIMEOUT 300 SOURCES
  ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp
  area_emitter_test.cpp
  point_emitter_test.cpp)
