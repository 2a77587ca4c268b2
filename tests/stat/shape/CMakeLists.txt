# Chi-square tests of the shapes' own direct sampling (Shape::sampleDirect) against the density
# built from their ray hits.
lp_add_test(stat_shape LABELS stat TIMEOUT 300 SOURCES
  ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp
  shape_direct_sampling_test.cpp)
