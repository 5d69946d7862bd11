# The worker pool (base/rc_pool.h): every index once, the stop, the clamps.
add_executable(test_pool test_pool.c)
target_compile_options(test_pool PRIVATE ${RC_WARNINGS} -Wno-missing-prototypes)
target_link_libraries(test_pool PRIVATE rc_base PkgConfig::CMOCKA)
add_test(NAME base_pool COMMAND test_pool)
# The string builder (base/rc_sb.h): byte-exact growth, out of memory reported.
add_executable(test_sb test_sb.c)
target_compile_options(test_sb PRIVATE ${RC_WARNINGS} -Wno-missing-prototypes)
target_link_libraries(test_sb PRIVATE rc_base PkgConfig::CMOCKA)
target_link_options(test_sb PRIVATE -Wl,--wrap=realloc)
add_test(NAME base_sb COMMAND test_sb)
# The CSV reader (base/rc_csv.h): fields, lines, names, numbers, messages.
add_executable(test_csv test_csv.c)
target_compile_options(test_csv PRIVATE ${RC_WARNINGS} -Wno-missing-prototypes)
target_link_libraries(test_csv PRIVATE rc_base PkgConfig::CMOCKA)
add_test(NAME base_csv COMMAND test_csv)
# The vector helpers (base/rc_vec.h, header only): exact products, in-place cross.
add_executable(test_vec test_vec.c)
target_compile_options(test_vec PRIVATE ${RC_WARNINGS} -Wno-missing-prototypes)
target_link_libraries(test_vec PRIVATE rc_base PkgConfig::CMOCKA)
add_test(NAME base_vec COMMAND test_vec)
