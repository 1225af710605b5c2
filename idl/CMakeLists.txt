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
# lost/wire/checked_type.hpp: the generated types, checked against hostile bytes (ours, not generated).
target_include_directories(lost_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
set_target_properties(lost_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ROS 2 messages for drivers/ros2 (idl/ros2/*.idl, rmw_fastrtps's type names),
# generated the same way into their own folder.
set(ros2_idls builtin_interfaces std_msgs geometry_msgs nav_msgs sensor_msgs rosgraph_msgs)
set(ros2_dir ${gen_dir}/lost/ros2)
set(ros2_sources)
set(ros2_inputs)
foreach(name IN LISTS ros2_idls)
  list(APPEND ros2_sources ${ros2_dir}/${name}.cxx ${ros2_dir}/${name}PubSubTypes.cxx)
  list(APPEND ros2_headers ${ros2_dir}/${name}.h ${ros2_dir}/${name}PubSubTypes.h)
  list(APPEND ros2_inputs ${CMAKE_CURRENT_SOURCE_DIR}/ros2/${name}.idl)
endforeach()
add_custom_command(
  OUTPUT ${ros2_sources} ${ros2_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ros2_dir}
  COMMAND ${FASTDDSGEN} -replace -d ${ros2_dir} -I ${CMAKE_CURRENT_SOURCE_DIR}/ros2 ${ros2_inputs}
  DEPENDS ${ros2_inputs}
  COMMENT "fastddsgen idl/ros2"
  VERBATIM)
add_library(lost_ros2_idl STATIC ${ros2_sources} ${ros2_headers})
add_library(lost::ros2_idl ALIAS lost_ros2_idl)
# Included as "lost/ros2/nav_msgs.h"; the generated files include each other by bare name.
target_include_directories(lost_ros2_idl SYSTEM PUBLIC $<BUILD_INTERFACE:${gen_dir}> $<BUILD_INTERFACE:${ros2_dir}>)
target_link_libraries(lost_ros2_idl PUBLIC fastrtps fastcdr)
target_include_directories(lost_ros2_idl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
set_target_properties(lost_ros2_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
