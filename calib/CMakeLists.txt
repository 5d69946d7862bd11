# librc_calib: calibration against the published data and the validation table
# (docs/calibration.md). A client of the engine API (rotochute.h) with the
# optimisers and least squares of rc_numerics; it links neither the studies
# (the sweep runner) nor MPI (test calib_links_no_sweep checks).
add_library(rc_calib STATIC base.c fit.c table.c validate.c write.c)
rc_public_headers(rc_calib calib.h)
target_compile_options(rc_calib PRIVATE ${RC_WARNINGS})
target_link_libraries(rc_calib PUBLIC rc_engine rc_numerics rc_base m)
