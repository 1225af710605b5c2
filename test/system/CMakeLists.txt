# Real processes. Each test bounds its own time and stops what it starts.
add_test(NAME system.lost_sim_cli
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lost_sim_cli.sh $<TARGET_FILE:lost-sim> ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(system.lost_sim_cli PROPERTIES LABELS system TIMEOUT 600)
