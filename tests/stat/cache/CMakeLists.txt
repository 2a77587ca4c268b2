# The importance cache's distributions (core/cache): the lazy mixture search against q(j).
lp_add_test(stat_cache LABELS stat SOURCES mixture_sampling_test.cpp)
