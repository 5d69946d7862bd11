add_executable(bench_engine bench_engine.c)
target_link_libraries(bench_engine PRIVATE rc_engine)
target_compile_options(bench_engine PRIVATE ${RC_WARNINGS})
target_compile_definitions(bench_engine PRIVATE RC_BENCH_SOURCE="${CMAKE_SOURCE_DIR}")
