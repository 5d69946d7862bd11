# libFuzzer targets, one per input reader (ROTOCHUTE_FUZZ=ON with clang; the
# whole build is then instrumented for coverage and runs under ASan + UBSan).
# .ci/fuzz builds them, makes the dictionaries and seeds with fuzz_prepare,
# and runs each for a bounded time.
# White-box: every module's own folder, internal headers included.
foreach(folder ${RC_SOURCE_FOLDERS})
  include_directories(${CMAKE_SOURCE_DIR}/${folder})
endforeach()
add_library(rc_fuzz_util STATIC fuzz_util.c)
target_include_directories(rc_fuzz_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rc_fuzz_util PUBLIC rc_engine)
set(RC_FUZZ_TARGETS scene set study snapshot csv json)
foreach(t ${RC_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.c)
  target_link_libraries(fuzz_${t} PRIVATE rc_fuzz_util)
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(fuzz_${t} PRIVATE RC_FUZZ_SCENES="${CMAKE_SOURCE_DIR}/scenes")
  target_compile_options(fuzz_${t} PRIVATE ${RC_WARNINGS})
endforeach()
target_link_libraries(fuzz_study PRIVATE rc_studies)
target_link_libraries(fuzz_csv PRIVATE rc_base)
target_link_libraries(fuzz_json PRIVATE rc_reports)
add_executable(fuzz_prepare fuzz_prepare.c)
target_link_libraries(fuzz_prepare PRIVATE rc_studies m)
list(TRANSFORM RC_FUZZ_TARGETS PREPEND fuzz_ OUTPUT_VARIABLE RC_FUZZ_EXES)
add_custom_target(fuzz_all DEPENDS ${RC_FUZZ_EXES} fuzz_prepare)
