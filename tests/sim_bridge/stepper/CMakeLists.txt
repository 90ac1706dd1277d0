tacit_add_test(test_stepper SOURCES test_stepper.cpp LIBS tacit_stepper)
