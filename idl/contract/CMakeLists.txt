# tacit_dds: the topic table, sample validation and thin Fast DDS helpers for the shells
# (with DDS Security for participants when a security directory is given), and what the
# shells' main() functions share (shell.hpp).
add_library(tacit_dds STATIC tacit/contract/dds.cpp tacit/contract/validate.cpp
                             tacit/contract/security.cpp tacit/contract/shell.cpp)
target_include_directories(tacit_dds PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_dds PUBLIC tacit_msgs tacit_common spdlog::spdlog Threads::Threads
                                PRIVATE ${CMAKE_DL_LIBS})

# tacit_access: who may write and read which topic (the DDS Security policy, no DDS in it);
# tacit-access prints it as the documents deploy/security/init.sh signs.
add_library(tacit_access STATIC tacit/contract/access.cpp)
target_link_libraries(tacit_access PUBLIC tacit_dds)
add_executable(tacit-access access_main.cpp)
target_link_libraries(tacit-access PRIVATE tacit_access CLI11::CLI11)
