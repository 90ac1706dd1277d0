# The renderer and the recording outputs, tested directly (no DDS, no window).
tacit_add_test(test_viewer_render SOURCES test_render.cpp test_recording.cpp
  LIBS tacit_viewer_render TIMEOUT 60)

tacit_add_test(test_camera_view SOURCES test_camera_view.cpp
  LIBS tacit_viewer_camera tacit_camera TIMEOUT 60)

# The tacit-viewer process: its flags, and a smoke run beside a real lockstep game.
tacit_add_test(test_viewer_process SOURCES test_viewer_process.cpp
  LIBS tacit_viewer_render TIMEOUT 300 LABELS integration)
add_dependencies(test_viewer_process tacit-viewer tacit-sim tacit-agent)
