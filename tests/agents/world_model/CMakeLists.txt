# The world model: opponents' memory (merging, forgetting by age and by negative evidence).
tacit_add_test(test_world_model SOURCES test_world_model.cpp LIBS tacit_world_model)
