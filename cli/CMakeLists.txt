# The `rotochute` front end links only the engine, studies and calibration
# (libyaml, libm, MPI): the commands that need graphics are in the module
# rotochute-gfx.so, opened with dlopen when one of them runs (cli/gfx.h,
# docs/cli.md). Its commands are the X(name, ...) lines of cli/gfx.h; each
# is built from cli/cmd_NAME.c.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gfx.h)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/gfx.h _gfx_h)
string(REGEX MATCHALL "\n[ \t]*X\\([a-z_0-9]+," _gfx_entries "${_gfx_h}")
set(RC_GFX_SOURCES "")
foreach(e IN LISTS _gfx_entries)
  string(REGEX REPLACE "^\n[ \t]*X\\(([a-z_0-9]+),$" "\\1" _name "${e}")
  list(APPEND RC_GFX_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cmd_${_name}.c)
endforeach()
if(NOT RC_GFX_SOURCES)
  message(FATAL_ERROR "cli/gfx.h: no X(name, help) line found in RC_GFX_COMMANDS")
endif()

include(GNUInstallDirs)
set(RC_GFX_INSTALL_DIR "${CMAKE_INSTALL_FULL_LIBDIR}/rotochute" CACHE INTERNAL "where rotochute-gfx.so is installed")

file(GLOB RC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
list(REMOVE_ITEM RC_CLI_SOURCES ${RC_GFX_SOURCES})
add_executable(rotochute ${RC_CLI_SOURCES})
target_compile_options(rotochute PRIVATE ${RC_WARNINGS})
target_include_directories(rotochute PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(rotochute PRIVATE RC_GFX_INSTALL_DIR="${RC_GFX_INSTALL_DIR}")
target_link_libraries(rotochute PRIVATE rc_base rc_engine rc_studies rc_calib ${CMAKE_DL_LIBS})
# the module calls back into the engine, the studies and the calibration
set_target_properties(rotochute PROPERTIES ENABLE_EXPORTS ON
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}) # build/rotochute, as the README promises

if(TARGET rc_render AND TARGET rc_reports)
  add_library(rotochute-gfx MODULE ${RC_GFX_SOURCES})
  target_compile_options(rotochute-gfx PRIVATE ${RC_WARNINGS})
  target_include_directories(rotochute-gfx PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # The engine, studies and calibration come from the executable at
  # dlopen (RTLD_NOW: a missing one is an error there; test
  # cli_gfx_module_loads). -Bsymbolic: the module's own definitions win over
  # the front end's (cli_render_video, the snapshot reader).
  target_link_libraries(rotochute-gfx PRIVATE rc_render rc_reports rc_regress)
  # `report paper` calls the sweep and validation APIs; their code, like the
  # engine's, comes from the executable (headers only here)
  target_include_directories(rotochute-gfx PRIVATE $<TARGET_PROPERTY:rc_studies,INTERFACE_INCLUDE_DIRECTORIES>
                                                   $<TARGET_PROPERTY:rc_calib,INTERFACE_INCLUDE_DIRECTORIES>)
  add_dependencies(rotochute-gfx rotochute)
  target_link_options(rotochute-gfx PRIVATE -Wl,-Bsymbolic)
  set_target_properties(rotochute-gfx PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  set_target_properties(rc_render rc_reports rc_snapshot rc_base rc_regress PROPERTIES POSITION_INDEPENDENT_CODE ON)
  install(TARGETS rotochute-gfx LIBRARY DESTINATION ${RC_GFX_INSTALL_DIR})
endif()
install(TARGETS rotochute RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `report paper` finds the bundled scenes of an installed copy under
# PREFIX/share/rotochute (RC_DATA_DIR), with the hull assets beside them; the
# title page names the commit and build time (rc_buildinfo.h, refreshed at
# every build, rewritten only when the commit changes).
install(DIRECTORY ${CMAKE_SOURCE_DIR}/scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/rotochute)
install(FILES ${CMAKE_SOURCE_DIR}/assets/hull_contact.csv ${CMAKE_SOURCE_DIR}/assets/hull_visual.obj
              ${CMAKE_SOURCE_DIR}/assets/hull_visual_lod.obj
        DESTINATION ${CMAKE_INSTALL_DATADIR}/rotochute/assets)
if(TARGET rotochute-gfx)
  add_custom_target(rc_buildinfo
    COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/rc_buildinfo.h
            -P ${CMAKE_CURRENT_SOURCE_DIR}/buildinfo.cmake
    BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/rc_buildinfo.h)
  add_dependencies(rotochute-gfx rc_buildinfo)
  target_include_directories(rotochute-gfx PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
  set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/cmd_report.c APPEND PROPERTY COMPILE_DEFINITIONS
    RC_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/rotochute" RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
