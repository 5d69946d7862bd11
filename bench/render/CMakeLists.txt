# bench/render: frames per second at 1280x720 with shadows and 4x MSAA,
# render only and render + encode; peak RSS.  `build/bench/render/bench_render`
add_executable(bench_render bench_render.c)
target_link_libraries(bench_render PRIVATE rc_render rt_synth m)
target_compile_options(bench_render PRIVATE ${RC_WARNINGS})

# the CPU FXAA filter alone: ms per 1280x720 frame on 1 and 2 threads
#   `build/bench/render/bench_fxaa [runs] [reps] [frame.png ...]`
add_executable(bench_fxaa bench_fxaa.c)
target_link_libraries(bench_fxaa PRIVATE rc_render m)
target_compile_options(bench_fxaa PRIVATE ${RC_WARNINGS})
