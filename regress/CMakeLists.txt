# regress/: `rotochute regress` (issue 12): the contact scenes against their
# goldens.  A client of the engine (the contact event log), the renderer
# (frames through rc_render.h; the clip's H.264 writer) and the reports layer
# (JSON/CSV readers, plots, the PDF).
pkg_check_modules(RG_CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
add_library(rc_regress STATIC rg_image.c rg_trace.c rg_suite.c rg_report.c rg_clip.c)
rc_public_headers(rc_regress rg_suite.h rg_image.h rg_trace.h)
target_compile_options(rc_regress PRIVATE ${RC_WARNINGS})
# the pixel loops of the comparator run over every pixel of every image
set_source_files_properties(rg_image.c PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
target_compile_definitions(rc_regress PRIVATE RG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The engine is not linked here: in the graphics module (cli/gfx.h) its
# functions come from the front end, which exports them (docs/cli.md); the
# tests and the bench link rc_engine themselves.
target_include_directories(rc_regress PUBLIC ${CMAKE_BINARY_DIR}/include/rc_engine)
target_link_libraries(rc_regress PUBLIC rc_render rc_reports PkgConfig::RG_CAIRO m
  Threads::Threads)
