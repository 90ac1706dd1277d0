# The viewer: a DDS-free rendering and recording library (tested directly) and the
# tacit-viewer process shell that fills it from the topics.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio highgui)

add_library(tacit_viewer_render STATIC tacit/viewer/render.cpp tacit/viewer/recording.cpp)
target_include_directories(tacit_viewer_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# OpenCV 4.6's headers warn under C++20: include them as system headers.
target_include_directories(tacit_viewer_render SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tacit_viewer_render PUBLIC tacit_common opencv_core opencv_imgproc
                                                 opencv_imgcodecs opencv_videoio)

# A robot's camera image with its detections (--camera).
add_library(tacit_viewer_camera STATIC tacit/viewer/camera_view.cpp)
target_include_directories(tacit_viewer_camera PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_viewer_camera PUBLIC tacit_perception opencv_imgproc)

add_executable(tacit-viewer main.cpp)
target_include_directories(tacit-viewer SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tacit-viewer PRIVATE tacit_viewer_render tacit_viewer_camera tacit_dds opencv_highgui
                                           CLI11::CLI11 spdlog::spdlog)
