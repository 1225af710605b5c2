# DDS inside one process. Each test uses its own DDS domain id (60 to 69, 97 and 98 here; 71 and up are system tests).
add_executable(test_dds test_team_participant.cpp test_interfaces.cpp)
target_link_libraries(test_dds PRIVATE lost::dds GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_dds PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
gtest_discover_tests(test_dds PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# Static endpoint discovery between processes (one participant each, as lost-agent runs): domain 98.
add_executable(static_peer static_peer.cpp)
target_link_libraries(static_peer PRIVATE lost::dds lost::warnings)
add_executable(test_static_discovery test_static_discovery.cpp)
target_link_libraries(test_static_discovery PRIVATE lost::dds GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_static_discovery PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml"
                                                         LOST_STATIC_PEER="$<TARGET_FILE:static_peer>")
add_dependencies(test_static_discovery static_peer)
gtest_discover_tests(test_static_discovery PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

add_executable(test_agent_node test_agent_node.cpp)
target_link_libraries(test_agent_node PRIVATE lost::agent_node GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_agent_node PRIVATE LOST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
gtest_discover_tests(test_agent_node PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

add_executable(test_monitor_node test_monitor_node.cpp)
target_link_libraries(test_monitor_node PRIVATE lost::monitor GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_monitor_node PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
gtest_discover_tests(test_monitor_node PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# ROS 2 wire types against a second DDS implementation: a Cyclone DDS peer
# whose types come from Cyclone's own IDL compiler (idlc) and its own IDL.
# ROS 2 tests use domains 80 to 89.
enable_language(C)
find_package(CycloneDDS REQUIRED)
find_program(IDLC idlc REQUIRED)
set(cyclone_gen ${CMAKE_CURRENT_BINARY_DIR}/cyclone)
add_custom_command(
  OUTPUT ${cyclone_gen}/ros2_msgs.c ${cyclone_gen}/ros2_msgs.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${cyclone_gen}
  COMMAND ${IDLC} -x final -o ${cyclone_gen} ${CMAKE_CURRENT_SOURCE_DIR}/cyclone/ros2_msgs.idl
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cyclone/ros2_msgs.idl
  COMMENT "idlc cyclone/ros2_msgs.idl"
  VERBATIM)
add_executable(ros2_cyclone_peer cyclone/cyclone_peer.c ${cyclone_gen}/ros2_msgs.c)
target_include_directories(ros2_cyclone_peer PRIVATE ${cyclone_gen} ${CMAKE_CURRENT_SOURCE_DIR}/cyclone)
target_link_libraries(ros2_cyclone_peer PRIVATE CycloneDDS::ddsc)
set_target_properties(ros2_cyclone_peer PROPERTIES C_STANDARD 11)

add_executable(test_ros2_interop test_ros2_interop.cpp)
target_include_directories(test_ros2_interop PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_ros2_interop PRIVATE lost::ros2_driver GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_ros2_interop PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml"
                                                     LOST_CYCLONE_PEER="$<TARGET_FILE:ros2_cyclone_peer>")
add_dependencies(test_ros2_interop ros2_cyclone_peer)
gtest_discover_tests(test_ros2_interop PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

add_executable(test_ros2_driver test_ros2_driver.cpp)
target_link_libraries(test_ros2_driver PRIVATE lost::ros2_driver GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_ros2_driver PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
gtest_discover_tests(test_ros2_driver PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# DDS Security: a keystore made by deploy/lost-keys, on domains 90-93.
add_executable(test_security test_security.cpp)
target_link_libraries(test_security PRIVATE lost::dds GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_security PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml"
                                                 LOST_KEYS="${PROJECT_SOURCE_DIR}/deploy/lost-keys")
gtest_discover_tests(test_security PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)
