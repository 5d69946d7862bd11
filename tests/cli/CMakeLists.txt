# The front end and its graphics module (cli/gfx.h, docs/cli.md).
add_test(NAME cli_no_graphics_at_startup
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/no_graphics.sh $<TARGET_FILE:rotochute> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/no_graphics)
add_test(NAME cli_gfx_module_missing
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/gfx_missing.sh $<TARGET_FILE:rotochute>
          ${CMAKE_CURRENT_BINARY_DIR}/gfx_missing ${RC_GFX_INSTALL_DIR})
set_tests_properties(cli_gfx_module_missing PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME cli_options
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/options.sh $<TARGET_FILE:rotochute> ${CMAKE_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/options)
