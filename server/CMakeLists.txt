# rw_server: the daemon's library (DDS entities, QoS, frame scheduler, config,
# aircraft catalog, signals, status and events) and the command-line tools.
file(GLOB RW_SERVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rw_server STATIC ${RW_SERVER_SOURCES})
target_include_directories(rw_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                     PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rw_server PUBLIC rw_physics rw_idl fastrtps fastcdr yaml-cpp
                                       Threads::Threads)
# sd_notify for the Type=notify service (systemd_notify.cc); not in any public
# header, so private.
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
target_link_libraries(rw_server PRIVATE PkgConfig::LIBSYSTEMD)
# Fallback locations compiled into the library (DefaultAircraftDir(),
# DefaultDdsProfilePath()); environment variables override them at run time.
target_compile_definitions(rw_server PRIVATE
    RW_SOURCE_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
rw_target_flags(rw_server)

# Every executable of the project goes to <build>/bin.
set(RW_BIN_DIR ${CMAKE_BINARY_DIR}/bin)

# rw_add_tool(<name> <source>...): builds the executable <name> linked to
# rw_server, with the project's flags, into <build>/bin.
function(rw_add_tool name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rw_server)
  rw_target_flags(${name})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${RW_BIN_DIR})
endfunction()

# One tool per directory: server/tools/<name>/main.cc becomes the executable
# <name>; the directory's other .cc files (the tool's own code) become the
# library <name>-lib, which the tool's tests in tests/tools/<name>/ link too.
# A missing or empty tools/ directory builds no tool.
file(GLOB RW_TOOL_MAINS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*/main.cc)
foreach(main ${RW_TOOL_MAINS})
  get_filename_component(tool_dir ${main} DIRECTORY)
  get_filename_component(tool_name ${tool_dir} NAME)
  file(GLOB tool_sources CONFIGURE_DEPENDS ${tool_dir}/*.cc)
  list(REMOVE_ITEM tool_sources ${main})
  rw_add_tool(${tool_name} ${main})
  if(tool_sources)
    add_library(${tool_name}-lib STATIC ${tool_sources})
    target_link_libraries(${tool_name}-lib PUBLIC rw_server)
    target_include_directories(${tool_name}-lib PUBLIC ${tool_dir})
    rw_target_flags(${tool_name}-lib)
    target_link_libraries(${tool_name} PRIVATE ${tool_name}-lib)
  endif()
endforeach()

# rotorwash-station's live views: ncurses (the terminal view), cpp-httplib (the
# web view) and the web view's page, web/index.html, compiled in as a string
# (web_page.cc in the build tree).
if(TARGET rotorwash-station-lib)
  set(CURSES_NEED_NCURSES TRUE)
  find_package(Curses REQUIRED)
  pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
  set(rw_station_page ${CMAKE_CURRENT_SOURCE_DIR}/tools/rotorwash-station/web/index.html)
  set(rw_station_page_cc ${CMAKE_CURRENT_BINARY_DIR}/rotorwash-station/web_page.cc)
  add_custom_command(
    OUTPUT ${rw_station_page_cc}
    COMMAND ${CMAKE_COMMAND} -DIN=${rw_station_page} -DOUT=${rw_station_page_cc}
            -DNAMESPACE=rw::station -DSYMBOL=kWebPageTemplate
            -P ${PROJECT_SOURCE_DIR}/cmake/RwEmbedText.cmake
    DEPENDS ${rw_station_page} ${PROJECT_SOURCE_DIR}/cmake/RwEmbedText.cmake
    COMMENT "Embedding rotorwash-station's web page"
    VERBATIM)
  target_sources(rotorwash-station-lib PRIVATE ${rw_station_page_cc})
  target_include_directories(rotorwash-station-lib PRIVATE ${CURSES_INCLUDE_DIRS})
  target_link_libraries(rotorwash-station-lib PUBLIC ${CURSES_LIBRARIES} PkgConfig::CPP_HTTPLIB)
endif()
# rotorwash-station records to SQLite (libsqlite3-dev) and plots with gnuplot
# (gnuplot-nox, run as a program at report time, not linked).
if(TARGET rotorwash-station-lib)
  find_package(SQLite3 REQUIRED)
  target_link_libraries(rotorwash-station-lib PUBLIC SQLite::SQLite3)
endif()
