# rw_idl: C++ types and Fast DDS PubSubTypes generated from the wire contract
# (rotorwash.idl) by fastddsgen at build time. The generated code lives only in
# the build tree (never in git) and is not warning clean, so rw_target_flags is
# not applied and its include directory is a SYSTEM include for dependants.
find_program(RW_FASTDDSGEN fastddsgen REQUIRED)

set(RW_IDL_FILES ${CMAKE_CURRENT_SOURCE_DIR}/rotorwash.idl)
set(RW_IDL_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
# Consumers include "rotorwash/rotorwash.h" etc.
set(RW_IDL_OUT_DIR ${RW_IDL_GEN_DIR}/rotorwash)
file(MAKE_DIRECTORY ${RW_IDL_OUT_DIR})

set(RW_IDL_SOURCES "")
foreach(idl ${RW_IDL_FILES})
  get_filename_component(base ${idl} NAME_WE)
  set(outputs
      ${RW_IDL_OUT_DIR}/${base}.h
      ${RW_IDL_OUT_DIR}/${base}.cxx
      ${RW_IDL_OUT_DIR}/${base}PubSubTypes.h
      ${RW_IDL_OUT_DIR}/${base}PubSubTypes.cxx)
  # The types and their PubSubTypes, without -typeobject: the wire format
  # (XCDR1, @final) does not depend on it.
  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${RW_FASTDDSGEN} -replace -cs -I ${CMAKE_CURRENT_SOURCE_DIR}
            -d ${RW_IDL_OUT_DIR} ${idl}
    DEPENDS ${idl}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "fastddsgen: generating C++ from ${base}.idl"
    VERBATIM)
  # The TypeObjects (<base>TypeObject.h: register<base>Types()), which Fast
  # DDS's default SQL content filter needs: on a station to parse a
  # ContentFilteredTopic's expression, on the daemon to evaluate it writer
  # side (rw/server/icd_topics.h RegisterIcdTypes registers them once). Only
  # these two files of a second -typeobject run are kept: with -typeobject,
  # fastddsgen 2.3 also makes every type's constructor call
  # register<base>Types() (84 TypeObjectFactory insertions for this IDL,
  # under its mutex, for every sample and every nested Vec3 constructed).
  set(typeobject_outputs ${RW_IDL_OUT_DIR}/${base}TypeObject.h ${RW_IDL_OUT_DIR}/${base}TypeObject.cxx)
  set(typeobject_tmp ${RW_IDL_GEN_DIR}/typeobject_run)
  add_custom_command(
    OUTPUT ${typeobject_outputs}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${typeobject_tmp}
    COMMAND ${RW_FASTDDSGEN} -replace -cs -typeobject -I ${CMAKE_CURRENT_SOURCE_DIR}
            -d ${typeobject_tmp} ${idl}
    COMMAND ${CMAKE_COMMAND} -E copy ${typeobject_tmp}/${base}TypeObject.h
            ${typeobject_tmp}/${base}TypeObject.cxx ${RW_IDL_OUT_DIR}
    DEPENDS ${idl}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "fastddsgen: generating the TypeObjects of ${base}.idl"
    VERBATIM)
  list(APPEND RW_IDL_SOURCES ${outputs} ${typeobject_outputs})
endforeach()

add_library(rw_idl STATIC ${RW_IDL_SOURCES})
target_include_directories(rw_idl SYSTEM PUBLIC ${RW_IDL_GEN_DIR})
target_link_libraries(rw_idl PUBLIC fastrtps fastcdr)
set_target_properties(rw_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
