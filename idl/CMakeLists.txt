# The topic contract: message types generated from IDL at build time (never committed),
# the one header that names every topic and QoS profile, and the thin DDS helpers that
# every process shell uses.
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(TACIT_GEN_DIR "${CMAKE_CURRENT_BINARY_DIR}/gen/tacit_msgs")
set(TACIT_IDL "${CMAKE_CURRENT_SOURCE_DIR}/tacit_msgs.idl")
set(TACIT_GEN_SOURCES
    "${TACIT_GEN_DIR}/tacit_msgs.cxx" "${TACIT_GEN_DIR}/tacit_msgsPubSubTypes.cxx")
set(TACIT_GEN_HEADERS
    "${TACIT_GEN_DIR}/tacit_msgs.h" "${TACIT_GEN_DIR}/tacit_msgsPubSubTypes.h")
add_custom_command(
  OUTPUT ${TACIT_GEN_SOURCES} ${TACIT_GEN_HEADERS}
  COMMAND ${CMAKE_COMMAND} -E make_directory "${TACIT_GEN_DIR}"
  COMMAND ${FASTDDSGEN} -replace -d "${TACIT_GEN_DIR}" "${TACIT_IDL}" > /dev/null
  DEPENDS "${TACIT_IDL}"
  COMMENT "fastddsgen: generating the topic contract from tacit_msgs.idl"
  VERBATIM)

# Generated code is third-party style: compile it without our warning flags.
add_library(tacit_msgs STATIC ${TACIT_GEN_SOURCES})
target_include_directories(tacit_msgs SYSTEM PUBLIC "${CMAKE_CURRENT_BINARY_DIR}/gen")
target_compile_options(tacit_msgs PRIVATE -w)
target_link_libraries(tacit_msgs PUBLIC fastcdr fastrtps)
set_target_properties(tacit_msgs PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(common)
add_subdirectory(contract)
