tacit_add_test(test_world SOURCES test_world.cpp LIBS tacit_sim)
tacit_add_test(test_scenario SOURCES test_scenario.cpp LIBS tacit_sim)
