# librc_calib: calibration against the published data and the validation table
# (issue 3, docs/calibration.md).  Uses the Nelder-Mead and Brent of rc_studies.
add_library(rc_calib STATIC base.c fit.c table.c validate.c write.c)
target_include_directories(rc_calib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(rc_calib PRIVATE ${RC_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(rc_calib PUBLIC rc_engine rc_studies Threads::Threads m)

# cli/cmd_calibrate.c and cli/cmd_validate.c need this library; cli/CMakeLists.txt
# is not ours, so link it once every directory has been read (as rc_studies does).
function(rc_calib_link_cli)
  if(TARGET rotochute)
    target_link_libraries(rotochute PRIVATE rc_calib)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL rc_calib_link_cli)
