# Perception: what the camera sees, as landmark and object sightings (DDS-free, OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_library(tacit_perception STATIC tacit/perception/colour_table.cpp tacit/perception/detector.cpp)
target_include_directories(tacit_perception PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
# OpenCV 4.6's headers warn under C++20: include them as system headers.
target_include_directories(tacit_perception SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tacit_perception PUBLIC tacit_common tacit_localization tacit_world_model
                                              opencv_core opencv_imgproc)
