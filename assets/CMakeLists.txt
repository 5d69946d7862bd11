# The hull generator. Its outputs are committed in assets/; the test
# hull_assets_current regenerates them and compares byte for byte.
add_executable(hullgen hullgen.c)
target_link_libraries(hullgen PRIVATE m)
target_compile_options(hullgen PRIVATE ${RC_WARNINGS})
