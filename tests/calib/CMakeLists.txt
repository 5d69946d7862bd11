# Tests of librc_calib (docs/calibration.md).
rc_cmocka_tests(calib rc_calib mass table validate trace)

# The command line: `rotochute validate` passes on the committed parameters
# (exit 0), and `rotochute calibrate --quick` is deterministic.
add_test(NAME calib_validate_cli
         COMMAND $<TARGET_FILE:rotochute> validate --scenes ${CMAKE_SOURCE_DIR}/scenes
                 --out ${CMAKE_CURRENT_BINARY_DIR}/validate_cli)
set_tests_properties(calib_validate_cli PROPERTIES TIMEOUT 120 LABELS calib)
add_test(NAME calib_calibrate_cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/calibrate_cli.sh $<TARGET_FILE:rotochute>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/calibrate_cli)
# about ten times longer under the sanitizers (.ci/run)
if(ROTOCHUTE_SANITIZE)
  set_tests_properties(calib_calibrate_cli PROPERTIES TIMEOUT 900 LABELS calib)
else()
  set_tests_properties(calib_calibrate_cli PROPERTIES TIMEOUT 120 LABELS calib)
endif()
add_test(NAME calib_assets_cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/assets_cli.sh $<TARGET_FILE:rotochute>
                 ${CMAKE_SOURCE_DIR} ${RC_ASSET_DIR} ${CMAKE_CURRENT_BINARY_DIR}/assets_cli)
set_tests_properties(calib_assets_cli PROPERTIES TIMEOUT 120 LABELS calib)
add_test(NAME calib_sensitivity_cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sensitivity_cli.sh $<TARGET_FILE:rotochute>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/sensitivity_cli)
set_tests_properties(calib_sensitivity_cli PROPERTIES TIMEOUT 300 LABELS calib)

# Layering as a test: calibration is a client of the engine API and of
# rc_numerics; it links neither the studies (the sweep runner) nor MPI. Two
# facts are checked: the CMake link closure of rc_calib (every target and
# library it links, directly or through another) holds no rc_studies and no
# MPI; and a program that references all of librc_calib (link_probe.c) and
# links only rc_calib holds no symbol that librc_studies defines and
# references no MPI symbol. Without nm (binutils) it fails rather than passes.
function(rc_link_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" t "${t}")
    if(t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    if(TARGET ${t})
      foreach(prop LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
        get_target_property(libs ${t} ${prop})
        if(libs)
          list(APPEND todo ${libs})
        endif()
      endforeach()
    endif()
  endwhile()
  set(${out} "${seen}" PARENT_SCOPE)
endfunction()
rc_link_closure(rc_calib _calib_links)
string(REPLACE ";" " " _calib_links "${_calib_links}")
add_executable(calib_link_probe link_probe.c)
target_compile_options(calib_link_probe PRIVATE ${RC_WARNINGS})
target_link_libraries(calib_link_probe PRIVATE rc_calib)
add_test(NAME calib_links_no_sweep
  COMMAND sh -c "links='${_calib_links}'; \
case \" $links \" in *' rc_calib '*) ;; *) echo \"no link closure of rc_calib: cannot check\"; exit 1;; esac; \
for l in $links; do case $l in rc_studies|*MPI*|*mpi*) echo \"rc_calib links $l (closure: $links)\"; exit 1;; esac; done; \
command -v nm >/dev/null || { echo 'nm not found (install binutils): cannot check'; exit 1; }; \
studies=$(nm --defined-only -g $<TARGET_FILE:rc_studies> | awk 'NF==3{print $3}' | sort -u) || exit 1; \
test -n \"$studies\" || { echo 'nm listed no symbol of librc_studies: cannot check'; exit 1; }; \
probe=$(nm $<TARGET_FILE:calib_link_probe> | awk '{print $NF}' | sort -u) || exit 1; \
printf '%s\\n' \"$probe\" | grep -qx rc_calib_fit || { echo 'the probe lacks rc_calib_fit: cannot check'; exit 1; }; \
both=$(printf '%s\\n' \"$probe\" | grep -Fx \"$studies\"); \
test -z \"$both\" || { echo \"calibration holds symbols of librc_studies: $both\"; exit 1; }; \
! printf '%s\\n' \"$probe\" | grep -E '^(P?MPI_|ompi_)' || { echo 'calibration references MPI'; exit 1; }")

# Calibration is a client of the engine API: its sources include no engine
# header but rotochute.h, and nothing of the studies.
add_test(NAME calib_public_api
  COMMAND sh -c "cd '${CMAKE_SOURCE_DIR}' || exit 1; n=0; \
for f in calib/*.c calib/*.h; do \
  for h in $(sed -n 's/^#include \"\\(.*\\)\"/\\1/p' $f); do n=$((n+1)); \
    if [ -e engine/$h ] && [ $h != rotochute.h ]; then echo \"$f includes the engine's private $h\"; exit 1; fi; \
    if [ -e studies/$h ]; then echo \"$f includes the studies' $h\"; exit 1; fi; \
  done; \
done; test $n -gt 5 || { echo 'found no include to check'; exit 1; }")
set_tests_properties(calib_links_no_sweep calib_public_api PROPERTIES LABELS calib)
