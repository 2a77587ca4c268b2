# Each subfolder with a CMakeLists.txt is one group of tests (lp_add_test_folders, tests/CMakeLists.txt).
lp_add_test_folders()
