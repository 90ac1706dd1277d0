tacit_add_test(test_demonstrator
  SOURCES test_demonstrator.cpp test_demonstrator_avoid.cpp test_demonstrator_get.cpp
          test_demonstrator_defend.cpp test_belief_by_tick.cpp
  LIBS tacit_demonstrator)
