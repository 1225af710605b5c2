# Real processes. Each test bounds its own time and stops what it starts.
add_test(NAME system.lost_sim_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lost_sim_cli.sh $<TARGET_FILE:lost-sim> ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(system.lost_sim_cli PROPERTIES LABELS system TIMEOUT 600)

add_test(NAME system.world_suite COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/world_suite.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:lost-sim>)
set_tests_properties(system.world_suite PROPERTIES LABELS system TIMEOUT 600)

add_executable(trip_listener trip_listener.cpp)
target_link_libraries(trip_listener PRIVATE lost::dds CLI11::CLI11 lost::warnings)

add_test(NAME system.agents_team
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agents_team.sh $<TARGET_FILE:lost-agent> $<TARGET_FILE:trip_listener>
                 $<TARGET_FILE:lost-ctl> ${PROJECT_SOURCE_DIR}/deploy 71)
set_tests_properties(system.agents_team PROPERTIES LABELS system TIMEOUT 1800)

add_test(NAME system.agent_notify
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/agent_notify.sh $<TARGET_FILE:lost-agent> ${PROJECT_SOURCE_DIR}/deploy 73)
set_tests_properties(system.agent_notify PROPERTIES LABELS system TIMEOUT 120)

add_test(NAME system.monitor_team
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/monitor_team.sh $<TARGET_FILE:lost-agent> $<TARGET_FILE:lost-monitor>
                 $<TARGET_FILE:lost-ctl> $<TARGET_FILE:trip_listener> ${PROJECT_SOURCE_DIR}/deploy 74)
set_tests_properties(system.monitor_team PROPERTIES LABELS system TIMEOUT 1800)

# The package of a sanitizer build would hold sanitizer binaries: only the default preset runs it.
if(NOT LOST_SANITIZE)
  add_test(NAME system.package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(system.package PROPERTIES LABELS system TIMEOUT 300)
endif()

# Needs tcpdump and CAP_NET_RAW to watch the host's interfaces (skipped, exit 77, elsewhere).
add_test(NAME system.loopback_team COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/loopback_team.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(system.loopback_team PROPERTIES LABELS system TIMEOUT 300 SKIP_RETURN_CODE 77)

# A new user's first run: every tool finds the profiles by itself (domain 72).
add_test(NAME system.profiles_lookup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/profiles_lookup.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin 72)
set_tests_properties(system.profiles_lookup PROPERTIES LABELS system TIMEOUT 120)

add_test(NAME system.lost_team COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lost_team.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(system.lost_team PROPERTIES LABELS system TIMEOUT 300)

# DDS Security: lost-team --secure on domain 87; intruders without keys.
add_test(NAME system.secure_team COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/secure_team.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(system.secure_team PROPERTIES LABELS system TIMEOUT 300)
# ... and on the wire, domain 88: a capture of a secure trail holds nothing of it (tcpdump; exit 77 without).
add_executable(wire_peer wire_peer.cpp)
target_link_libraries(wire_peer PRIVATE lost::dds CLI11::CLI11 lost::warnings)
add_test(NAME system.wire_secrecy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/wire_secrecy.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:wire_peer>)
set_tests_properties(system.wire_secrecy PROPERTIES LABELS system TIMEOUT 300 SKIP_RETURN_CODE 77)

# Multi-host: network namespaces as hosts (root with CAP_NET_ADMIN; skipped, exit 77, elsewhere).
add_test(NAME system.netns_team
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_team.sh $<TARGET_FILE:lost-agent> $<TARGET_FILE:lost-monitor>
                 ${PROJECT_SOURCE_DIR}/deploy 76)
add_test(NAME system.netns_discovery
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_discovery.sh $<TARGET_FILE:lost-agent> $<TARGET_FILE:lost-monitor>
                 $<TARGET_FILE:lost-ctl> ${PROJECT_SOURCE_DIR}/deploy 77)
add_test(NAME system.netns_interfaces
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/netns_interfaces.sh $<TARGET_FILE:lost-agent> $<TARGET_FILE:lost-ctl>
                 ${PROJECT_SOURCE_DIR}/deploy 78)
set_tests_properties(system.netns_team system.netns_discovery system.netns_interfaces PROPERTIES
                     LABELS "system;netns" TIMEOUT 1800 SKIP_RETURN_CODE 77)

# The ROS 2 path: lost-agents with the ROS 2 driver drive lost-rosbots (team domain 85, ROS domain 86).
add_test(NAME system.ros2_team
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ros2_team.sh $<TARGET_FILE:lost-agent> $<TARGET_FILE:lost-rosbot>
                 $<TARGET_FILE:lost-monitor> ${PROJECT_SOURCE_DIR}/deploy 85 86)
set_tests_properties(system.ros2_team PROPERTIES LABELS system TIMEOUT 900)

# lost-team (Python) and core::parse_duration (test_core) answer the shared duration cases alike.
add_test(NAME system.duration_grammar
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/duration_grammar.py ${PROJECT_SOURCE_DIR}/deploy/lost-team
                 ${PROJECT_SOURCE_DIR}/test/data/durations.txt)
set_tests_properties(system.duration_grammar PROPERTIES LABELS system TIMEOUT 60)

# Hostile input against a live team (domain 79): lost_attack floods every
# topic while four agents work; the trip rate, memory and the monitor's
# counters are checked (memory not under the sanitizers: see the script).
add_executable(lost_attack lost_attack.cpp)
target_link_libraries(lost_attack PRIVATE lost::dds CLI11::CLI11 lost::warnings)
add_test(NAME system.attack_team COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/attack_team.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin 79
                                         $<$<BOOL:${LOST_SANITIZE}>:--sanitized>)
set_tests_properties(system.attack_team PROPERTIES LABELS system TIMEOUT 600)

# The web console in headless Chromium against a live team (domain 89); the screenshot goes to test-artefacts/.
add_test(NAME system.web_console COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web_console.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin 89
                                         ${CMAKE_BINARY_DIR}/test-artefacts)
set_tests_properties(system.web_console PROPERTIES LABELS system TIMEOUT 300)
# ... and a task Event sent from it with --http-token (domain 75).
add_test(NAME system.web_events COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/web_events.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/bin 75)
set_tests_properties(system.web_events PROPERTIES LABELS system TIMEOUT 120)
