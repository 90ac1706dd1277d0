tacit_add_test(test_colour_table SOURCES test_colour_table.cpp LIBS tacit_perception)
# The detector on the sim's camera images (the renderer is the test's image source).
tacit_add_test(test_detector SOURCES test_detector.cpp LIBS tacit_perception tacit_camera)
# The particle filter on the camera's sightings (sim_robot.hpp walks the robot).
tacit_add_test(test_camera_localisation SOURCES test_camera_localisation.cpp
  LIBS tacit_perception tacit_camera)
target_include_directories(test_camera_localisation PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/../localization")
tacit_add_benchmark(bench_camera SOURCES bench_camera.cpp LIBS tacit_perception tacit_camera)
target_include_directories(bench_camera PRIVATE
  "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/../localization")
# The camera pipeline against the sim's detections model, scene by scene.
tacit_add_test(test_camera_vs_detections SOURCES test_camera_vs_detections.cpp
  LIBS tacit_perception tacit_camera)
