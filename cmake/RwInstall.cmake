# Installation in FHS places (GNUInstallDirs): `cmake --install build`, or
# `DESTDIR=/tmp/stage cmake --install build` to stage. With the default
# prefix /usr (the Debian layout):
#   /usr/bin/{rotorwashd,rotorwash-flow,rotorwash-sim,rotorwash-station}
#   /etc/rotorwashd/{rotorwashd,hazard,physics}.yaml     daemon config
#   /etc/rotorwashd/aircraft/*.yaml                       aircraft type catalog
#   /etc/rotorwashd/dds/*.xml                             DDS XML profiles
#   /usr/lib/systemd/system/rotorwashd.service            the systemd unit
#   /usr/share/rotorwashd/{scenarios,points}/             examples
#   /usr/share/doc/rotorwashd/README.md
# The configuration directory and the paths written into the unit are fixed
# at configure time: choose the prefix with -DCMAKE_INSTALL_PREFIX, not with
# `cmake --install --prefix`.
# The default prefix is /usr, not /usr/local: the config loaders fall back to
# /etc/rotorwashd, where GNUInstallDirs puts sysconf files only for /usr.
if(CMAKE_INSTALL_PREFIX_INITIALIZED_TO_DEFAULT)
  set(CMAKE_INSTALL_PREFIX /usr CACHE PATH "Install prefix" FORCE)
endif()
include(GNUInstallDirs)

set(RW_INSTALL_CONFIG_DIR ${CMAKE_INSTALL_FULL_SYSCONFDIR}/rotorwashd)
set(RW_SYSTEMD_UNIT_DIR lib/systemd/system CACHE STRING
    "Directory of the systemd unit, relative to CMAKE_INSTALL_PREFIX")

# Executables; a tool that is not built (yet) is skipped.
foreach(tool rotorwashd rotorwash-flow rotorwash-sim rotorwash-station)
  if(TARGET ${tool})
    install(TARGETS ${tool} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
endforeach()

# Daemon configuration; a file not written yet is skipped.
foreach(file rotorwashd.yaml hazard.yaml physics.yaml)
  if(EXISTS ${PROJECT_SOURCE_DIR}/config/${file})
    install(FILES ${PROJECT_SOURCE_DIR}/config/${file} DESTINATION ${RW_INSTALL_CONFIG_DIR})
  endif()
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/aircraft/
        DESTINATION ${RW_INSTALL_CONFIG_DIR}/aircraft FILES_MATCHING PATTERN "*.yaml")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/dds/
        DESTINATION ${RW_INSTALL_CONFIG_DIR}/dds FILES_MATCHING PATTERN "*.xml")
# DDS Security: the templates (above, dds/secure/*.xml) and the script that
# signs them, which reads the templates from its own directory.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/config/dds/secure/make_pki.sh
        DESTINATION ${RW_INSTALL_CONFIG_DIR}/dds/secure)
foreach(dir scenarios points)
  if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/config/${dir})
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/config/${dir}/
            DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorwashd/${dir})
  endif()
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The unit, with the /usr layout of config/systemd/rotorwashd.service
# replaced by the configured directories.
set(RW_UNIT_SOURCE ${PROJECT_SOURCE_DIR}/config/systemd/rotorwashd.service)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RW_UNIT_SOURCE})
file(READ ${RW_UNIT_SOURCE} rw_unit)
string(REPLACE "=/usr/bin/" "=${CMAKE_INSTALL_FULL_BINDIR}/" rw_unit "${rw_unit}")
string(REPLACE "/etc/rotorwashd" "${RW_INSTALL_CONFIG_DIR}" rw_unit "${rw_unit}")
string(REPLACE "file:///usr/share/doc/rotorwashd" "file://${CMAKE_INSTALL_FULL_DOCDIR}"
       rw_unit "${rw_unit}")
set(RW_UNIT_FILE ${PROJECT_BINARY_DIR}/systemd/rotorwashd.service)
file(CONFIGURE OUTPUT ${RW_UNIT_FILE} CONTENT "${rw_unit}" @ONLY)
install(FILES ${RW_UNIT_FILE} DESTINATION ${RW_SYSTEMD_UNIT_DIR})

# The unit and the config directory were fixed for the configure-time prefix.
install(CODE "
  if(NOT CMAKE_INSTALL_PREFIX STREQUAL \"${CMAKE_INSTALL_PREFIX}\")
    message(WARNING \"rotorwashd: installing to prefix \${CMAKE_INSTALL_PREFIX}, but the \"
            \"configuration goes to ${RW_INSTALL_CONFIG_DIR} and the unit names \"
            \"${CMAKE_INSTALL_FULL_BINDIR}/rotorwashd (configured for ${CMAKE_INSTALL_PREFIX}); \"
            \"reconfigure with -DCMAKE_INSTALL_PREFIX instead\")
  endif()")
