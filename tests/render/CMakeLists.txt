# tests/render: renderer tests (issue 5). Goldens in golden/; re-bless with
#   RC_BLESS=1 ctest -R render_golden   (then review and commit the PNG)
add_library(rt_synth STATIC rt_synth.c)
target_include_directories(rt_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_synth PUBLIC rc_snapshot m)
target_compile_options(rt_synth PRIVATE ${RC_WARNINGS})

add_executable(rr_synth rt_synth_main.c)
target_link_libraries(rr_synth PRIVATE rt_synth)
target_compile_options(rr_synth PRIVATE ${RC_WARNINGS})

pkg_check_modules(RT_AV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
add_executable(test_render test_render.c ${CMAKE_CURRENT_SOURCE_DIR}/../../cli/cmd_render.c
  ${CMAKE_CURRENT_SOURCE_DIR}/../../cli/opt.c)
target_include_directories(test_render PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../cli)
target_compile_definitions(test_render PRIVATE
  RT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
target_link_libraries(test_render PRIVATE rc_render rt_synth PkgConfig::CMOCKA PkgConfig::RT_AV m)
target_compile_options(test_render PRIVATE ${RC_WARNINGS})
# OSMesa that gives no context, in front of the CLI (render_osmesa_fail);
# never sanitized itself, so that it can sit in front of a sanitized program
add_library(osmesa_fail_shim MODULE osmesa_fail_shim.c)
target_compile_options(osmesa_fail_shim PRIVATE -fno-sanitize=all)
target_link_options(osmesa_fail_shim PRIVATE -fno-sanitize=all)
foreach(t golden mp4 frame_count deterministic bad_snapshots osmesa_fail memory_flat
          contact_sheet cli fxaa fxaa_render fxaa_oracle progress)
  add_test(NAME render_${t} COMMAND test_render test_${t})
  set_tests_properties(render_${t} PROPERTIES TIMEOUT 120 LABELS render
    ENVIRONMENT "RT_ROTOCHUTE=$<TARGET_FILE:rotochute>;RT_OSMESA_FAIL_SHIM=$<TARGET_FILE:osmesa_fail_shim>")
endforeach()

# The system-1 hop as `.ci/main` makes it (default video options), with the
# preview and the poster; the tests below read it.
set(RT_S1 ${CMAKE_CURRENT_BINARY_DIR}/system1)
add_test(NAME render_system1_setup
  COMMAND $<TARGET_FILE:rotochute> run ${PROJECT_SOURCE_DIR}/scenes/system1.yaml --out ${RT_S1}
          --video ${RT_S1}/hop.mp4 --preview ${RT_S1}/hop.gif --poster ${RT_S1}/poster.png)
set_tests_properties(render_system1_setup PROPERTIES FIXTURES_SETUP rt_system1 TIMEOUT 300
  LABELS render)
foreach(t system1_hop system1_labels system1_preview)
  add_test(NAME render_${t} COMMAND test_render test_${t})
  set_tests_properties(render_${t} PROPERTIES TIMEOUT 300 LABELS render
    FIXTURES_REQUIRED rt_system1 ENVIRONMENT "RT_SYSTEM1=${RT_S1}")
endforeach()

# The shaping_over climb (about 40 m): the side view frames it from far away
set(RT_SHAPING ${CMAKE_CURRENT_BINARY_DIR}/shaping_over)
add_test(NAME render_shaping_setup
  COMMAND $<TARGET_FILE:rotochute> run ${PROJECT_SOURCE_DIR}/scenes/shaping_over.yaml --out ${RT_SHAPING})
set_tests_properties(render_shaping_setup PROPERTIES FIXTURES_SETUP rt_shaping TIMEOUT 120
  LABELS render)
foreach(t wide_fog wide_labels)
  add_test(NAME render_${t} COMMAND test_render test_${t})
  set_tests_properties(render_${t} PROPERTIES TIMEOUT 120 LABELS render
    FIXTURES_REQUIRED rt_shaping ENVIRONMENT "RT_SHAPING=${RT_SHAPING}")
endforeach()

add_executable(test_units test_units.c)
target_link_libraries(test_units PRIVATE rc_render rt_synth PkgConfig::CMOCKA m)
target_compile_options(test_units PRIVATE ${RC_WARNINGS})
foreach(t rings yuv timemap side_ruler ruler_step sheet_caption)
  add_test(NAME render_unit_${t} COMMAND test_units test_${t})
  set_tests_properties(render_unit_${t} PROPERTIES TIMEOUT 60 LABELS render)
endforeach()
