# Statistical tests of the emitters: chi-square of sampleDirect()/sampleRay() against their
# pdfs, value/pdf and weight consistency, positions, power, orientation conventions.
lp_add_test(stat_emitter LABELS stat TIMEOUT 300 SOURCES
  ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp
  area_emitter_test.cpp
  point_emitter_test.cpp
  test_spot_directional.cpp
  test_environment.cpp
  test_sunsky.cpp)
