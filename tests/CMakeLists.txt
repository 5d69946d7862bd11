# One subdirectory per module; each owns its tests (cmocka) and goldens.
# White-box: every module's own folder, internal headers included.
foreach(folder ${RC_SOURCE_FOLDERS})
  include_directories(${CMAKE_SOURCE_DIR}/${folder})
endforeach()
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# rc_cmocka_tests(MODULE LIB NAME...): for each NAME the cmocka program
# test_MODULE_NAME from test_NAME.c, linked with LIB, run as the test
# MODULE_NAME (label MODULE, 120 s); it sees RC_SOURCE_DIR (the source tree)
# and RC_WORK_DIR (the calling folder's build folder).
function(rc_cmocka_tests module lib)
  foreach(t ${ARGN})
    add_executable(test_${module}_${t} test_${t}.c)
    target_compile_options(test_${module}_${t} PRIVATE ${RC_WARNINGS})
    target_compile_definitions(test_${module}_${t} PRIVATE RC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                               RC_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
    target_link_libraries(test_${module}_${t} PRIVATE ${lib} PkgConfig::CMOCKA m)
    add_test(NAME ${module}_${t} COMMAND test_${module}_${t})
    set_tests_properties(${module}_${t} PROPERTIES TIMEOUT 120 LABELS ${module})
  endforeach()
endfunction()
foreach(module base numerics layout engine render reports studies calib cli hardening regress faults)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# The repository stands alone (docs/spec.md, docs/data.md): the checker
# itself, on generated trees with and without each defect.
add_test(NAME docs_standalone_selftest
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs_standalone.sh --self-test)
# ... and the repository itself: no citation of a file outside it, and every
# docs/spec.md / docs/data.md citation names a section the doc has.
add_test(NAME docs_standalone
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/docs_standalone.sh ${PROJECT_SOURCE_DIR})
