# Tests of librc_studies (docs/studies.md).
rc_cmocka_tests(studies rc_studies sweep shape settle oom)
# every allocation goes through test_oom.c's wrappers, which fail the one chosen
target_link_options(test_studies_oom PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc)

set(_mpirun "")
if(RC_STUDIES_MPI AND MPIEXEC_EXECUTABLE)
  set(_mpirun ${MPIEXEC_EXECUTABLE})
endif()
add_test(NAME studies_sweep_cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.sh $<TARGET_FILE:rotochute> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli ${_mpirun})
set_tests_properties(studies_sweep_cli PROPERTIES TIMEOUT 120 LABELS studies)
