# The rooms of src/: one folder, one CMake target each, in one order. A room may include its own
# headers and those of the rooms before it, never one after it (README.md "Layout").
# mocast_check_room(ROOM TARGET) adds a build step to TARGET that fails when a file of ROOM
# includes a room that is not allowed to it; it reruns whenever one of the room's files changes.
set(MOCAST_ROOMS base motion model render session scene export viewer cli)
# Which earlier rooms each room may use (render knows no motion and no model; session no GL).
set(MOCAST_ROOM_USES_base "")
set(MOCAST_ROOM_USES_motion base)
set(MOCAST_ROOM_USES_model base motion)
set(MOCAST_ROOM_USES_render base)
set(MOCAST_ROOM_USES_session base motion model)
set(MOCAST_ROOM_USES_scene base motion model render session)
set(MOCAST_ROOM_USES_export base motion model render session scene)
set(MOCAST_ROOM_USES_viewer base motion model render session scene export)
set(MOCAST_ROOM_USES_cli base motion model render session scene export viewer)

function(mocast_check_room room target)
  file(GLOB files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${room}/*.h ${CMAKE_SOURCE_DIR}/src/${room}/*.cpp)
  set(allowed ${room} ${MOCAST_ROOM_USES_${room}})
  string(REPLACE ";" "," allowed_arg "${allowed}")
  string(REPLACE ";" "," rooms_arg "${MOCAST_ROOMS}")
  set(stamp ${CMAKE_CURRENT_BINARY_DIR}/${target}_rooms.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DROOM=${room} -DALLOWED=${allowed_arg} -DROOMS=${rooms_arg}
            -DSOURCE_DIR=${CMAKE_SOURCE_DIR}/src/${room} -DSTAMP=${stamp}
            -P ${CMAKE_SOURCE_DIR}/cmake/check_room_includes.cmake
    DEPENDS ${files} ${CMAKE_SOURCE_DIR}/cmake/check_room_includes.cmake
    COMMENT "rooms: checking what src/${room} includes")
  add_custom_target(${target}_rooms DEPENDS ${stamp})
  add_dependencies(${target} ${target}_rooms)
endfunction()
