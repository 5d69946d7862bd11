# librc_numerics: the optimisers (Nelder-Mead, Brent) and least-squares fits
# (linear, ellipse) that the studies and the calibration share. The C library
# and libm only: no engine, no threads, no MPI (test calib_links_no_sweep).
add_library(rc_numerics STATIC optim.c fit.c)
target_include_directories(rc_numerics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(rc_numerics PRIVATE ${RC_WARNINGS})
target_link_libraries(rc_numerics PUBLIC m)
