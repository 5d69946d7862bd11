# tests/reports: the plotting layer and the report (issue 6).
# Golden images live in golden/; re-bless after an intended change with
#   RC_BLESS=1 ctest -R report_golden   (then review and commit the PNGs)
set(RP_TEST_DEFS RP_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
                 RP_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
foreach(t ticks json golden ellipse build run pages)
  add_executable(test_reports_${t} test_reports_${t}.c)
  target_compile_options(test_reports_${t} PRIVATE ${RC_WARNINGS})
  target_compile_definitions(test_reports_${t} PRIVATE ${RP_TEST_DEFS})
  target_link_libraries(test_reports_${t} PRIVATE rc_reports PkgConfig::CMOCKA)
  add_test(NAME report_${t} COMMAND test_reports_${t})
endforeach()
# the page goldens through the regression work's perceptual comparator
# (regress/rg_image.c: YIQ distance with anti-aliasing detection, and SSIM)
target_link_libraries(test_reports_pages PRIVATE rc_regress)
# The command line: a missing or malformed input gives exit 2 and no PDF.
add_test(NAME report_cli_errors
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors.sh $<TARGET_FILE:rotochute>
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_errors)
# fontconfig's process-lifetime caches are not ours (-DROTOCHUTE_SANITIZE=ON)
set_tests_properties(report_ticks report_json report_golden report_ellipse report_build report_run
                     report_pages
                     report_cli_errors PROPERTIES
                     ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp")
# The command-line tests, each a script run as SCRIPT ROTOCHUTE SOURCE_DIR WORK_DIR:
#  json_names: scene names that need JSON escaping survive summary.json and the report;
#  pub_scene: a validated configuration's scene report shows the papers'
#    numbers (under any name), a changed scene says it has none;
#  validation_cache, study_cache: the validation table and paper mode's study
#    results are reused while their keys match and made again, saying why,
#    when an input changed (docs/reports.md, "Cache").
foreach(t json_names pub_scene validation_cache study_cache)
  add_test(NAME report_${t}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh $<TARGET_FILE:rotochute>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${t})
  # the report's fontconfig caches, as above
  set_tests_properties(report_${t} PROPERTIES
                       ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp")
endforeach()
