# bench/reports: time the full paper report from cached results, and the same
# figures drawn by matplotlib from the same CSVs (not a test).
#   build-reports/bench/reports/bench_reports WORK [RUNS]
add_executable(bench_reports bench_reports.c)
target_compile_options(bench_reports PRIVATE ${RC_WARNINGS})
target_compile_definitions(bench_reports PRIVATE
  RP_MPL_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/mpl_figures.py")
target_link_libraries(bench_reports PRIVATE rc_reports)
