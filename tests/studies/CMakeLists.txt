# Tests of librc_studies (docs/studies.md).
set(_defs RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" RC_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
foreach(t sweep shape settle)
  add_executable(test_studies_${t} test_${t}.c)
  target_compile_options(test_studies_${t} PRIVATE ${RC_WARNINGS})
  target_compile_definitions(test_studies_${t} PRIVATE ${_defs})
  target_link_libraries(test_studies_${t} PRIVATE rc_studies PkgConfig::CMOCKA m)
  add_test(NAME studies_${t} COMMAND test_studies_${t})
  set_tests_properties(studies_${t} PROPERTIES TIMEOUT 120 LABELS studies)
endforeach()

set(_mpirun "")
if(RC_STUDIES_MPI AND MPIEXEC_EXECUTABLE)
  set(_mpirun ${MPIEXEC_EXECUTABLE})
endif()
add_test(NAME studies_sweep_cli
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_cli.sh $<TARGET_FILE:rotochute> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cli ${_mpirun})
set_tests_properties(studies_sweep_cli PROPERTIES TIMEOUT 120 LABELS studies)
