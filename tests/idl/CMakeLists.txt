tacit_add_test(test_contract SOURCES test_contract.cpp LIBS tacit_dds TIMEOUT 120)
