# Distributed rendering under mpirun on this machine (docs/distributed.md). Labelled regression:
# whole renders through the launcher, and so outside the sanitizer tree, where the MPI runtime
# would run uninstrumented inside instrumented ranks. Skips with the reason where mpirun or MPI
# is missing.
lp_add_test(test_distributed LABELS regression TIMEOUT 600 COST 20 SOURCES distributed_test.cpp)
add_dependencies(test_distributed lightpath)
if(LIGHTPATH_HAVE_MPI)
  target_compile_definitions(test_distributed PRIVATE LIGHTPATH_TEST_HAVE_MPI=1)
else()
  target_compile_definitions(test_distributed PRIVATE LIGHTPATH_TEST_HAVE_MPI=0)
endif()
