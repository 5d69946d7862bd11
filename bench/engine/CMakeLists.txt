add_executable(bench_engine bench_engine.c)
target_link_libraries(bench_engine PRIVATE rc_engine)
target_compile_options(bench_engine PRIVATE ${RC_WARNINGS})
target_compile_definitions(bench_engine PRIVATE RC_BENCH_SOURCE="${CMAKE_SOURCE_DIR}")

# what each output of a run costs (and the history's number formatting)
add_executable(bench_outputs bench_outputs.c)
target_link_libraries(bench_outputs PRIVATE rc_engine)
target_compile_options(bench_outputs PRIVATE ${RC_WARNINGS})
target_compile_definitions(bench_outputs PRIVATE RC_BENCH_SOURCE="${CMAKE_SOURCE_DIR}")

# instruction counts (callgrind) of whole runs, for builds given on the command line:
#   sh bench/engine/bench_instr.sh build/rotochute OTHER/rotochute

# bench_outputs of two builds in interleaved rounds (the previous build against this one):
#   sh bench/engine/bench_outputs_ab.sh OLD/build/bench/engine/bench_outputs build/bench/engine/bench_outputs 8
