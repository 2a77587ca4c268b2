# Benchmark scripts (not tests): copied next to the lightpath executable.
configure_file(bench_path_vs_bdpt.sh ${CMAKE_BINARY_DIR}/bench_path_vs_bdpt.sh COPYONLY)
configure_file(pass_time.py ${CMAKE_BINARY_DIR}/pass_time.py COPYONLY)
configure_file(throughput.py ${CMAKE_BINARY_DIR}/throughput.py COPYONLY)
configure_file(scaling.py ${CMAKE_BINARY_DIR}/scaling.py COPYONLY)
