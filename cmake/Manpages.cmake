# A man page per tool, made by help2man from the tool's own --help and
# --version (so they cannot disagree), gzipped as Debian installs them:
# build/man/<tool>.1.gz, installed into share/man/man1.
find_program(HELP2MAN help2man REQUIRED)   # deploy/install-deps.sh installs it
find_program(GZIP gzip REQUIRED)

# lost-team and lost-keys are scripts: their version is written in them, and must be the project's.
foreach(script lost-team lost-keys)
  file(STRINGS ${PROJECT_SOURCE_DIR}/deploy/${script} script_version REGEX "^VERSION = ")
  if(NOT script_version MATCHES "^VERSION = \"${PROJECT_VERSION}\"")
    message(FATAL_ERROR "deploy/${script} says '${script_version}'; the project is ${PROJECT_VERSION}")
  endif()
endforeach()

set(lost_man_pages)
function(lost_man_page tool program summary)
  set(page ${CMAKE_BINARY_DIR}/man/${tool}.1.gz)
  add_custom_command(
    OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/man
    COMMAND ${HELP2MAN} --no-info --section 1 --name ${summary} --output ${CMAKE_BINARY_DIR}/man/${tool}.1 ${program}
    COMMAND ${GZIP} -9nf ${CMAKE_BINARY_DIR}/man/${tool}.1
    DEPENDS ${ARGN}
    COMMENT "man page for ${tool}"
    VERBATIM)
  set(lost_man_pages ${lost_man_pages} ${page} PARENT_SCOPE)
endfunction()

lost_man_page(lost-agent $<TARGET_FILE:lost-agent> "one LOST robot: driver, trail store and controller, sharing trails over DDS" lost-agent)
lost_man_page(lost-monitor $<TARGET_FILE:lost-monitor> "log a LOST team's trips, crumbs and statuses, draw its console and figures" lost-monitor)
lost_man_page(lost-ctl $<TARGET_FILE:lost-ctl> "operator tool for a LOST team: statuses and task Events" lost-ctl)
lost_man_page(lost-sim $<TARGET_FILE:lost-sim> "a LOST robot team in one process, faster than real time" lost-sim)
lost_man_page(lost-rosbot $<TARGET_FILE:lost-rosbot> "a scenario's robot, simulated, as a ROS 2 base" lost-rosbot)
lost_man_page(lost-team ${PROJECT_SOURCE_DIR}/deploy/lost-team "start a LOST team of agents and a monitor on this machine"
              ${PROJECT_SOURCE_DIR}/deploy/lost-team)
lost_man_page(lost-keys ${PROJECT_SOURCE_DIR}/deploy/lost-keys "the keystore of a secure LOST team (DDS Security), with openssl"
              ${PROJECT_SOURCE_DIR}/deploy/lost-keys)
add_custom_target(man ALL DEPENDS ${lost_man_pages})
install(FILES ${lost_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
