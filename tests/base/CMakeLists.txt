# base/: the worker pool (rc_pool.h: every index once, the stop, the clamps),
# the string builder (rc_sb.h: byte-exact growth, out of memory reported), the
# CSV reader (rc_csv.h: fields, lines, names, numbers, messages) and the
# vector helpers (rc_vec.h, header only: exact products, in-place cross).
rc_cmocka_tests(base rc_base pool rows sb csv vec)
# the string builder's out-of-memory paths: realloc fails on request
target_link_options(test_base_sb PRIVATE -Wl,--wrap=realloc)
