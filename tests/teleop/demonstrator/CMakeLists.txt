tacit_add_test(test_demonstrator
  SOURCES test_demonstrator.cpp
  LIBS tacit_demonstrator)
