# Integration tests: the real executables, run as processes.

# rotorwash-flow command line: bad arguments exit 2 with a message on
# stderr; a short good run writes the header and one row per point.
if(TARGET rotorwash-flow)
  add_test(NAME integration_flow_cli
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/flow_cli_test.sh
                   $<TARGET_FILE:rotorwash-flow> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/flow_cli)
  set_tests_properties(integration_flow_cli PROPERTIES TIMEOUT 120)
endif()

# rotorwash-sim command line: bad arguments and configs exit 2 naming what
# is wrong; a short good run writes poses, cables and the hazard grid.
if(TARGET rotorwash-sim)
  add_test(NAME integration_sim_cli
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sim_cli_test.sh
                   $<TARGET_FILE:rotorwash-sim> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/sim_cli)
  set_tests_properties(integration_sim_cli PROPERTIES TIMEOUT 120)
endif()

# Scripted-station tests (issue 10): the real rotorwashd and rotorwash-station
# processes over the loopback DDS profile (config/dds/loopback.xml), each test
# on its own domain id in 100..160 so that tests running in parallel never
# see each other. Each test is a python3 driver (station_harness.py) run as
#   python3 TEST.py BIN_DIR SOURCE_DIR WORK_DIR DOMAIN_ID
find_package(Python3 COMPONENTS Interpreter)
# rw_station_test(<name> <domain id> <timeout s> [NEEDS_DAEMON] [SERIAL]).
# SERIAL: the test measures wall-clock timing, so ctest -j runs it alone.
function(rw_station_test name domain timeout)
  cmake_parse_arguments(ARG "NEEDS_DAEMON;SERIAL" "" "" ${ARGN})
  if(NOT Python3_Interpreter_FOUND OR NOT TARGET rotorwash-station)
    return()
  endif()
  if(ARG_NEEDS_DAEMON AND NOT TARGET rotorwashd)
    return()
  endif()
  add_test(NAME integration_${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.py
                   ${PROJECT_BINARY_DIR}/bin ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/${name} ${domain})
  set_tests_properties(integration_${name} PROPERTIES TIMEOUT ${timeout} LABELS station)
  if(ARG_SERIAL)
    set_tests_properties(integration_${name} PROPERTIES RUN_SERIAL TRUE)
  endif()
endfunction()

rw_station_test(station_selftest 100 90)
rw_station_test(daemon_basic 101 150 NEEDS_DAEMON)
rw_station_test(uh60_hover 102 240 NEEDS_DAEMON)
rw_station_test(bad_inputs 103 120 NEEDS_DAEMON)
rw_station_test(federation 104 150 NEEDS_DAEMON)
rw_station_test(cable_swing 105 150 NEEDS_DAEMON)
rw_station_test(realtime_rate 106 90 NEEDS_DAEMON SERIAL)

# ---- systemd unit and install rules (branch systemd) ----------------------
# `cmake --install` into a DESTDIR stage puts binaries, config, catalog, DDS
# profiles and the unit in their FHS places, and `systemd-analyze verify`
# finds nothing to say about the installed rotorwashd.service. Skips (77)
# without systemd-analyze.
set(rw_installed_tools "")
foreach(tool rotorwashd rotorwash-flow rotorwash-sim rotorwash-station)
  if(TARGET ${tool})
    list(APPEND rw_installed_tools ${tool})
  endif()
endforeach()
string(REPLACE ";" "," rw_installed_tools "${rw_installed_tools}")
add_test(NAME integration_systemd_unit
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/systemd_unit_test.sh
                 ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/systemd_unit
                 ${CMAKE_INSTALL_PREFIX} ${CMAKE_INSTALL_FULL_BINDIR}
                 ${RW_INSTALL_CONFIG_DIR} ${RW_SYSTEMD_UNIT_DIR} "${rw_installed_tools}")
set_tests_properties(integration_systemd_unit PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
# ---- end systemd -----------------------------------------------------------
