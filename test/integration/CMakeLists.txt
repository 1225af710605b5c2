# DDS inside one process. Each test uses its own domain id (60 to 69 here; 71 and up are system tests).
add_executable(test_dds test_team_participant.cpp test_interfaces.cpp)
target_link_libraries(test_dds PRIVATE lost::dds GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_dds PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
gtest_discover_tests(test_dds PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

add_executable(test_agent_node test_agent_node.cpp)
target_link_libraries(test_agent_node PRIVATE lost::agent_node GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_agent_node PRIVATE LOST_DEPLOY_DIR="${PROJECT_SOURCE_DIR}/deploy")
gtest_discover_tests(test_agent_node PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)

add_executable(test_monitor_node test_monitor_node.cpp)
target_link_libraries(test_monitor_node PRIVATE lost::monitor GTest::gtest GTest::gtest_main lost::warnings)
target_compile_definitions(test_monitor_node PRIVATE LOST_DDS_PROFILES="${PROJECT_SOURCE_DIR}/deploy/dds/profiles.xml")
gtest_discover_tests(test_monitor_node PROPERTIES LABELS integration TIMEOUT 120 DISCOVERY_TIMEOUT 60)
