# What an observer makes of a team: the log rows, Table I, the frame tracker,
# the figures (SVG), the team view with its console and web JSON, and the
# HTML report. Pure, like core/, but not the robot's mind: lost-sim, the
# monitor and its web console use it; no agent decides with it.
set(web_sources ${CMAKE_CURRENT_SOURCE_DIR}/web/console.html ${CMAKE_CURRENT_SOURCE_DIR}/web/console.css
                ${CMAKE_CURRENT_SOURCE_DIR}/web/console.js)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/console_page.cpp
                   COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web
                           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/console_page.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
                   DEPENDS ${web_sources} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
                   COMMENT "Inlining the web console's page")
add_library(lost_report STATIC src/frames.cpp src/report.cpp src/run_recorder.cpp src/status_row.cpp src/team_view.cpp
                               src/web_api.cpp src/web_page.cpp ${CMAKE_CURRENT_BINARY_DIR}/console_page.cpp)
add_library(lost::report ALIAS lost_report)
target_include_directories(lost_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
find_package(nlohmann_json 3.10 REQUIRED)
target_link_libraries(lost_report PUBLIC lost::core nlohmann_json::nlohmann_json PRIVATE $<BUILD_INTERFACE:lost::warnings>)
set_target_properties(lost_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
