# The scripted trainer: plays the human with the joystick for each behaviour (Fig. 2).
add_library(tacit_demonstrator STATIC tacit/teleop/demonstrator.cpp)
target_include_directories(tacit_demonstrator PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_demonstrator PUBLIC tacit_cbr tacit_common)
