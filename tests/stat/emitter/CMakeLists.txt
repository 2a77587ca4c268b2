# Statistical tests of the emitters: chi-square of sampleDirect()/sampleRay() against their
# pdfs, value/pdf and weight consistency, positions, power, orientation conventions.
lp_add_test(stat_emitter LABELS stat TIMEOUT 300 SOURCES
  ${CMAKE_SOURCE_DIR}/tests/stat/common/chi2.cpp
  area_emitter_test.cpp
  point_emitter_test.cpp
  spot_directional_test.cpp
  environment_test.cpp
  sunsky_test.cpp)
