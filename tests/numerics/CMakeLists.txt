# Tests of librc_numerics: the optimisers and fits on analytic cases, linked
# against nothing but the library (no engine).
foreach(t optim fit)
  add_executable(test_numerics_${t} test_${t}.c)
  target_compile_options(test_numerics_${t} PRIVATE ${RC_WARNINGS})
  target_link_libraries(test_numerics_${t} PRIVATE rc_numerics PkgConfig::CMOCKA)
  add_test(NAME numerics_${t} COMMAND test_numerics_${t})
endforeach()
