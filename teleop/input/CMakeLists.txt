# Teleop input sources (joystick device, keyboard terminal) behind one polling interface.
# DDS-free, so the teleop process shell and the tests use the same code.
add_library(tacit_teleop_input STATIC
  tacit/teleop/input_source.cpp
  tacit/teleop/joystick_source.cpp
  tacit/teleop/raw_terminal.cpp
  tacit/teleop/keyboard_source.cpp)
target_include_directories(tacit_teleop_input PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_teleop_input PUBLIC tacit_common)
