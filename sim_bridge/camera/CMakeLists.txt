# The synthetic camera: renders what a robot's camera sees (DDS-free, OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(tacit_camera STATIC tacit/camera/renderer.cpp)
target_include_directories(tacit_camera PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# OpenCV 4.6's headers warn under C++20: include them as system headers.
target_include_directories(tacit_camera SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tacit_camera PUBLIC tacit_common opencv_core opencv_imgproc)
