# What an observer makes of a team: the log rows, Table I, the frame tracker
# and the figures (SVG). Pure, like core/, but not the robot's mind: lost-sim,
# the monitor and its web console use it; no agent decides with it.
set(web_sources ${CMAKE_CURRENT_SOURCE_DIR}/web/console.html ${CMAKE_CURRENT_SOURCE_DIR}/web/console.css
                ${CMAKE_CURRENT_SOURCE_DIR}/web/console.js)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/console_page.cpp
                   COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${CMAKE_CURRENT_SOURCE_DIR}/web
                           -DOUT=${CMAKE_CURRENT_BINARY_DIR}/console_page.cpp -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
                   DEPENDS ${web_sources} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_web.cmake
                   COMMENT "Inlining the web console's page")
add_library(lost_report STATIC src/frames.cpp src/report.cpp src/web_page.cpp ${CMAKE_CURRENT_BINARY_DIR}/console_page.cpp)
add_library(lost::report ALIAS lost_report)
target_include_directories(lost_report PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_report PUBLIC lost::core PRIVATE $<BUILD_INTERFACE:lost::warnings>)
set_target_properties(lost_report PROPERTIES POSITION_INDEPENDENT_CODE ON)
