# The base library: output files, folders, locks, signals (rc_base.h), the
# vector helpers of the engine and renderer (rc_vec.h, header only), the
# one worker pool (rc_pool.h), the background formatter of records
# (rc_rows.h), the one string builder (rc_sb.h) and the one
# CSV reader (rc_csv.h); the C library and threads only, linked by the
# snapshot module, engine, render, reports and the CLI.
find_package(Threads REQUIRED)
add_library(rc_base STATIC rc_base.c rc_pool.c rc_rows.c rc_sb.c rc_csv.c)
target_include_directories(rc_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(rc_base PRIVATE ${RC_WARNINGS})
target_link_libraries(rc_base PUBLIC Threads::Threads m)
