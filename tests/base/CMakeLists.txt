# The worker pool (base/rc_pool.h): every index once, the stop, the clamps.
add_executable(test_pool test_pool.c)
target_compile_options(test_pool PRIVATE ${RC_WARNINGS} -Wno-missing-prototypes)
target_link_libraries(test_pool PRIVATE rc_base PkgConfig::CMOCKA)
add_test(NAME base_pool COMMAND test_pool)
