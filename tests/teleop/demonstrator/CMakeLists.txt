tacit_add_test(test_demonstrator
  SOURCES test_demonstrator.cpp test_demonstrator_avoid.cpp
  LIBS tacit_demonstrator)
tacit_add_test(test_defend_demonstrator SOURCES test_defend_demonstrator.cpp
  LIBS tacit_demonstrator TIMEOUT 60)
