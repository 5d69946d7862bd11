# tests/render: renderer tests (issue 5). Goldens in golden/; re-bless with
#   RC_BLESS=1 ctest -R render_golden   (then review and commit the PNG)
add_library(rt_synth STATIC rt_synth.c)
target_include_directories(rt_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_synth PUBLIC rc_snapshot m)
target_compile_options(rt_synth PRIVATE ${RC_WARNINGS})

add_executable(rr_synth rt_synth_main.c)
target_link_libraries(rr_synth PRIVATE rt_synth)
target_compile_options(rr_synth PRIVATE ${RC_WARNINGS})
