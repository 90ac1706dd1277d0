tacit_add_test(test_common SOURCES test_geometry.cpp test_config.cpp LIBS tacit_common)
