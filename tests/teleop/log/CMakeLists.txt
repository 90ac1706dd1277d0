tacit_add_test(test_training_log SOURCES test_training_log.cpp LIBS tacit_training_log
  TIMEOUT 60)
