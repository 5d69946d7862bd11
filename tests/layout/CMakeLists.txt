# The libraries' boundaries as compiler facts (CMakeLists.txt,
# rc_public_headers): a client that links a library sees its public headers
# and nothing else. Each probe is one #include compiled with exactly the
# include folders that linking the library gives; boundaries.sh builds every
# probe and checks that the allowed ones compile and the forbidden ones fail
# for want of that header. Not white-box: this folder drops the source
# folders that tests/ adds for the other tests.
set_property(DIRECTORY PROPERTY INCLUDE_DIRECTORIES "")
set(RC_PROBES
  # library      header              expected
  rc_render      snapshot.h          ok
  rc_render      rc_render.h         ok
  rc_render      model.h             hidden
  rc_render      rotochute.h         hidden
  rc_reports     rp_report.h         ok
  rc_reports     model.h             hidden
  rc_reports     rotochute.h         hidden
  rc_reports     rr_scene.h          hidden
  rc_studies     studies.h           ok
  rc_studies     model.h             hidden
  rc_calib       calib.h             ok
  rc_calib       model.h             hidden
  rc_calib       study_internal.h    hidden
  rc_regress     rg_suite.h          ok
  rc_regress     model.h             hidden
  rc_regress     rr_scene.h          hidden
  rc_regress     rp_internal.h       hidden
  rc_engine      rotochute.h         ok
  rc_engine      snapshot_fields.h   hidden)
set(probes "")
list(LENGTH RC_PROBES n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 3)
  math(EXPR j "${i} + 1")
  math(EXPR k "${i} + 2")
  list(GET RC_PROBES ${i} lib)
  list(GET RC_PROBES ${j} hdr)
  list(GET RC_PROBES ${k} want)
  string(MAKE_C_IDENTIFIER "probe_${lib}_${hdr}" name)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL probe.c)
  target_compile_definitions(${name} PRIVATE "PROBE_HEADER=\"${hdr}\"")
  target_link_libraries(${name} PRIVATE ${lib})
  list(APPEND probes "${name}:${hdr}:${want}")
endforeach()
add_test(NAME layout_boundaries
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/boundaries.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${probes})
set_tests_properties(layout_boundaries PROPERTIES TIMEOUT 300)
