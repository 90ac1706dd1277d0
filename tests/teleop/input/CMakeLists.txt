# openpty() lives in libutil.
tacit_add_test(test_teleop_input
  SOURCES test_joystick_source.cpp test_keyboard_source.cpp
  LIBS tacit_teleop_input util Threads::Threads
  TIMEOUT 60)
