# lost-agent's DDS side: the edge conversion and the team participant.
add_library(lost_agent_dds STATIC src/convert.cpp src/team_participant.cpp)
add_library(lost::agent_dds ALIAS lost_agent_dds)
target_include_directories(lost_agent_dds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_agent_dds PUBLIC lost::idl lost::core PRIVATE $<BUILD_INTERFACE:lost::warnings>)
