# `cmake --install` in FHS places (with --prefix /usr, as the package does):
#   /usr/bin                      lost-agent, lost-monitor, lost-ctl, lost-sim, lost-rosbot, lost-team, lost-keys
#   /usr/lib/systemd/system       lost-agent@.service, lost-monitor.service
#   /usr/share/lost/dds           profiles.xml (the units point FASTRTPS_DEFAULT_PROFILES_FILE here)
#   /usr/share/lost/{maps,scenarios}
#   /usr/share/doc/lost           README.md, docs/*.md, examples/ (an agent config, /etc/default/lost-monitor, ros2/: ROS 2 robots,
#                                 systemd/: the units' DDS Security drop-ins)
#   /etc/lost/keys                the keystore's enclaves for this host (made 0700, user lost, by postinst)
#   /etc/lost/agents              one NAME.yaml per robot of this host (empty: enable nothing)
#   /etc/default/lost-monitor     lost-monitor.service's options (a conffile)
#   /usr/share/doc/lost/copyright the Debian copyright file (Apache-2.0)
#   /usr/share/man/man1           a man page per tool (cmake/Manpages.cmake)
# (The default prefix, /usr, is set at the top of CMakeLists.txt.)
include(GNUInstallDirs)   # with /usr, SYSCONFDIR is /etc
include(cmake/Manpages.cmake)

install(TARGETS lost-agent lost-monitor lost-ctl lost-sim lost-rosbot RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS deploy/lost-team deploy/lost-keys DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES deploy/systemd/lost-agent@.service deploy/systemd/lost-monitor.service
        DESTINATION lib/systemd/system)
install(FILES deploy/dds/profiles.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/lost/dds)
install(FILES deploy/maps/office.yaml deploy/maps/office.pgm deploy/maps/campus.yaml deploy/maps/campus.pgm
        DESTINATION ${CMAKE_INSTALL_DATADIR}/lost/maps)
install(FILES deploy/scenarios/office.yaml deploy/scenarios/office_late.yaml deploy/scenarios/campus.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/lost/scenarios)
install(FILES README.md docs/architecture.md docs/core.md docs/simulator.md docs/agent.md docs/ros2.md docs/monitor.md
              docs/deployment.md docs/experiments.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES deploy/debian/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
# The monitor's defaults (team and domain of the example agent), a conffile: an upgrade keeps the admin's edits.
install(FILES deploy/examples/lost-monitor.default DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/default RENAME lost-monitor)
install(FILES deploy/examples/agent.yaml deploy/examples/lost-monitor.default DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(FILES deploy/examples/ros2/turtlebot4-jazzy.yaml deploy/examples/ros2/turtlebot3-humble.yaml
              deploy/examples/ros2/gazebo-diff-drive.yaml DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples/ros2)
install(FILES deploy/systemd/secure/lost-agent-keystore.conf deploy/systemd/secure/lost-monitor-keystore.conf
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples/systemd)
install(DIRECTORY DESTINATION ${CMAKE_INSTALL_FULL_SYSCONFDIR}/lost/agents)

# CPack: a .deb that depends on Debian's runtime packages (dpkg-shlibdeps
# finds libfastrtps2.9 and the rest); its maintainer scripts make the `lost`
# user and enable no unit.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME lost)
set(CPACK_PACKAGE_VENDOR "LOST runtime")
# The package's Maintainer: the project's own address; a distributor who
# builds it sets theirs (-DLOST_MAINTAINER="Name <mail>").
set(LOST_MAINTAINER "LOST runtime maintainers <maintainers@users.noreply.lost.example>"
    CACHE STRING "the .deb's Maintainer field")
if(NOT LOST_MAINTAINER MATCHES "^[^<>]+ <[^<>@ ]+@[^<>@ ]+>$")
  message(FATAL_ERROR "LOST_MAINTAINER '${LOST_MAINTAINER}' is not 'Name <address>'")
endif()
set(CPACK_PACKAGE_CONTACT "${LOST_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "LOST: robot teams that share routes without a global map, on Fast DDS")
set(CPACK_PACKAGE_INSTALL_DIRECTORY /usr)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "adduser, python3, python3-yaml, openssl")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "fastdds-tools")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA
    ${PROJECT_SOURCE_DIR}/deploy/debian/postinst ${PROJECT_SOURCE_DIR}/deploy/debian/postrm
    ${PROJECT_SOURCE_DIR}/deploy/debian/conffiles)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
include(CPack)
