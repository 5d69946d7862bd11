# `cmake --build build --target bench_studies`: wall time of all of section C
# (scenes/studies/c*.yaml) with --jobs 1 and --jobs 2 (docs/studies.md).
add_custom_target(bench_studies
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench_studies.sh $<TARGET_FILE:rotochute> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work 1 2
  DEPENDS rotochute
  USES_TERMINAL
  COMMENT "Benchmark: section C studies, --jobs 1 and 2")

# bench_schedule JOBS STUDY.yaml...: how well the hand-out order keeps JOBS
# threads busy, from each item's CPU time on one thread (no machine effects).
add_executable(bench_schedule bench_schedule.c)
target_compile_options(bench_schedule PRIVATE ${RC_WARNINGS})
target_link_libraries(bench_schedule PRIVATE rc_studies)
