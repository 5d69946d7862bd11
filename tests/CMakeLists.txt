# One subdirectory per module; each owns its tests (cmocka) and goldens.
# White-box: every module's own folder, internal headers included.
foreach(folder ${RC_SOURCE_FOLDERS})
  include_directories(${CMAKE_SOURCE_DIR}/${folder})
endforeach()
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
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
