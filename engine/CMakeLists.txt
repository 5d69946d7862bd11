file(GLOB RC_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(rc_engine STATIC ${RC_ENGINE_SOURCES})
rc_public_headers(rc_engine rotochute.h events.h yaml_doc.h)
target_compile_options(rc_engine PRIVATE ${RC_WARNINGS})
target_compile_definitions(rc_engine PRIVATE RC_ASSET_DIR="${RC_ASSET_DIR}")
# The step is the hot loop of every sweep: -O3 outside Debug. With
# -ffp-contract=off and no fast-math it gives the same bytes as -O2 (checked
# on summary.json, history.csv and snapshots.rcs of system 1), about 25 % faster.
target_compile_options(rc_engine PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
# The ground-contact kernel (contact.c, ground_kernel) is vectorised only if
# the compiler may compute both sides of its selects and inline sqrt: neither
# option changes a value (no reassociation, no contraction), only errno and
# the floating-point exception flags, which nothing reads.
# And the zero rates of the ground's z components (ground_kernel's ds4, ds7)
# stay stores in the vectorised loop: made into memset calls (rep stos, tens
# of cycles to start for a few dozen contacts) they took a twentieth of the
# kernel's time; the option changes no arithmetic.
# (A GCC option: clang, which builds the fuzzers, has no such pass.)
set_source_files_properties(contact.c PROPERTIES COMPILE_OPTIONS
    "-fno-math-errno;-fno-trapping-math;$<$<C_COMPILER_ID:GNU>:-fno-tree-loop-distribute-patterns>")
# Only the C library, libm, libyaml and the snapshot module: no graphics,
# video or PDF library may appear here (test engine_links_no_graphics checks).
target_link_libraries(rc_engine PUBLIC rc_snapshot rc_base m PRIVATE PkgConfig::YAML)

# The same engine without the per-CPU clones of its hot functions (model.h,
# RC_HOT): only for test engine_clones_agree, which checks that the clones
# write the same bytes as the baseline build.
add_library(rc_engine_noclones STATIC EXCLUDE_FROM_ALL ${RC_ENGINE_SOURCES})
target_include_directories(rc_engine_noclones PUBLIC ${CMAKE_BINARY_DIR}/include/rc_engine PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(rc_engine_noclones PRIVATE ${RC_WARNINGS}
    $<$<NOT:$<CONFIG:Debug>>:-O3>)
target_compile_definitions(rc_engine_noclones PRIVATE RC_ASSET_DIR="${RC_ASSET_DIR}" RC_NO_CLONES)
target_link_libraries(rc_engine_noclones PUBLIC rc_snapshot rc_base m PRIVATE PkgConfig::YAML)
