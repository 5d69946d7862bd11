# librc_calib: calibration against the published data and the validation table
# (issue 3, docs/calibration.md).  Uses the Nelder-Mead and Brent of rc_studies.
add_library(rc_calib STATIC base.c fit.c table.c validate.c write.c)
target_include_directories(rc_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(rc_calib PRIVATE ${RC_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(rc_calib PUBLIC rc_engine rc_studies Threads::Threads m)

