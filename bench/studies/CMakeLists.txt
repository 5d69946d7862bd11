# `cmake --build build --target bench_studies`: wall time of all of section C
# (scenes/studies/c*.yaml) with --jobs 1 and --jobs 2 (docs/studies.md).
add_custom_target(bench_studies
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bench_studies.sh $<TARGET_FILE:rotochute> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work 1 2
  DEPENDS rotochute
  USES_TERMINAL
  COMMENT "Benchmark: section C studies, --jobs 1 and 2")
