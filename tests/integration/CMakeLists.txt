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
