# The team's DDS edge, shared by lost-agent, lost-monitor and lost-ctl: the
# one conversion between wire types and core types, and the team participant.
add_library(lost_dds STATIC src/convert.cpp src/discovery_servers.cpp src/interfaces.cpp src/profiles.cpp src/run_folder.cpp src/security.cpp
            src/static_discovery.cpp src/team_participant.cpp src/wire_types.cpp)
add_library(lost::dds ALIAS lost_dds)
target_include_directories(lost_dds PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(tinyxml2 REQUIRED)
find_package(OpenSSL REQUIRED)   # the enclave's certificates and signatures, checked before Fast DDS reads them
target_link_libraries(lost_dds PUBLIC lost::idl lost::core lost::report PRIVATE tinyxml2::tinyxml2 OpenSSL::Crypto spdlog::spdlog $<BUILD_INTERFACE:lost::warnings>)
