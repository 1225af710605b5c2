# fastddsgen runs at build time into the build tree; its output is never committed.
set(gen_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(gen_sources
  ${gen_dir}/lost/msg/lost.cxx
  ${gen_dir}/lost/msg/lostPubSubTypes.cxx)
set(gen_headers
  ${gen_dir}/lost/msg/lost.h
  ${gen_dir}/lost/msg/lostPubSubTypes.h)

find_program(FASTDDSGEN fastddsgen REQUIRED)
add_custom_command(
  OUTPUT ${gen_sources} ${gen_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen_dir}/lost/msg
  COMMAND ${FASTDDSGEN} -replace -d ${gen_dir}/lost/msg ${CMAKE_CURRENT_SOURCE_DIR}/lost.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lost.idl
  COMMENT "fastddsgen lost.idl"
  VERBATIM)

# Generated code: no project warnings, and its headers are system headers for users.
add_library(lost_idl STATIC ${gen_sources} ${gen_headers})
add_library(lost::idl ALIAS lost_idl)
target_include_directories(lost_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${gen_dir}> $<BUILD_INTERFACE:${gen_dir}/lost/msg>)
target_link_libraries(lost_idl PUBLIC fastrtps fastcdr)
set_target_properties(lost_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
