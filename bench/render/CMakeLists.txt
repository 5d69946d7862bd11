# bench/render: frames per second at 1280x720 with shadows and 4x MSAA,
# render only and render + encode; peak RSS.  `build/bench/render/bench_render`
add_executable(bench_render bench_render.c)
target_link_libraries(bench_render PRIVATE rc_render rt_synth m)
target_compile_options(bench_render PRIVATE ${RC_WARNINGS})
