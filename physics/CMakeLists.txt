# rw_physics: coupling of rw_core flow fields to ODE bodies (objects, contacts,
# cables, aerodynamic loads, stepping). No file formats: object files are
# loaded in rw_server (rw/server/object_config.h).
file(GLOB RW_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
add_library(rw_physics STATIC ${RW_PHYSICS_SOURCES})
target_include_directories(rw_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rw_physics PUBLIC rw_core PkgConfig::ODE)
rw_target_flags(rw_physics)
