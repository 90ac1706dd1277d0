add_library(tacit_agent_core STATIC tacit/agent/agent_core.cpp)
target_include_directories(tacit_agent_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tacit_agent_core PUBLIC tacit_localization tacit_world_model tacit_arbiter)
