tacit_add_test(test_contract SOURCES test_contract.cpp LIBS tacit_dds TIMEOUT 120)
tacit_add_test(test_access SOURCES test_access.cpp LIBS tacit_access)
tacit_add_test(test_robot_partitions SOURCES test_robot_partitions.cpp LIBS tacit_dds TIMEOUT 60)
tacit_add_benchmark(bench_dds SOURCES bench_dds.cpp LIBS tacit_dds)
