# Engine tests: physics against analytic cases and invariants, bad input,
# outputs and the snapshot format.
foreach(t kinematics physics scene outputs snapshot hop history oom)
  add_executable(test_engine_${t} test_${t}.c)
  target_link_libraries(test_engine_${t} PRIVATE rc_engine PkgConfig::CMOCKA m)
  target_compile_options(test_engine_${t} PRIVATE ${RC_WARNINGS} -Wno-missing-prototypes)
  target_compile_definitions(test_engine_${t} PRIVATE
    RC_TEST_ASSETS="${RC_ASSET_DIR}" RC_TEST_SOURCE="${CMAKE_SOURCE_DIR}"
    RC_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    RC_TEST_BIN="$<TARGET_FILE:rotochute>" RC_TEST_HULLGEN="$<TARGET_FILE:hullgen>")
  add_test(NAME engine_${t} COMMAND test_engine_${t})
  set_tests_properties(engine_${t} PROPERTIES WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
# Out of memory: the linker sends the engine's allocations through the
# test's wrappers, which fail the one chosen (test_oom.c).
target_link_options(test_engine_oom PRIVATE -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc)
find_package(ZLIB REQUIRED)
target_link_libraries(test_engine_snapshot PRIVATE ZLIB::ZLIB) # to forge a header's CRC
add_dependencies(test_engine_scene rotochute)
add_dependencies(test_engine_outputs rotochute hullgen)

# Layering as a test: the engine library references no graphics, video or PDF symbol.
# Without nm (binutils) the check cannot run: it fails rather than passes.
add_test(NAME engine_links_no_graphics
  COMMAND sh -c "command -v nm >/dev/null || { echo 'nm not found (install binutils): cannot check the engine links no graphics'; exit 1; }; u=$(nm -u $<TARGET_FILE:rc_engine>) || exit 1; test -n \"$u\" || { echo 'nm listed no undefined symbol: cannot check'; exit 1; }; ! printf '%s\\n' \"$u\" | grep -E -i 'osmesa|cairo|av_|avcodec|avformat|sws_|png_|glClear|pango'")

# docs/scene.md carries the schema table: it must match the code.
add_test(NAME engine_schema_doc_current
  COMMAND sh -c "$<TARGET_FILE:rotochute> run --schema | while IFS= read -r l; do grep -qxF -- \"$l\" '${CMAKE_SOURCE_DIR}/docs/scene.md' || { echo \"docs/scene.md lacks: $l (regenerate with rotochute run --schema)\"; exit 1; }; done")

# rc_test_variants(NAME SRC V1 LIB1 V2 LIB2 ...): the one program SRC built
# once per variant, as NAME_V linked with LIB, for tests that compare them.
function(rc_test_variants name src)
  set(rest ${ARGN})
  while(rest)
    list(POP_FRONT rest v lib)
    add_executable(${name}_${v} ${src})
    target_compile_options(${name}_${v} PRIVATE ${RC_WARNINGS})
    target_link_libraries(${name}_${v} PRIVATE ${lib})
  endwhile()
endfunction()

# The hot functions' per-CPU clones (model.h, RC_HOT) must write the same
# bytes as the build without them: same history, snapshots and summary for a
# scene with flight, landing, rocking and rest, and for one with obstacles
# and several hops.
rc_test_variants(run_scene run_scene.c cloned rc_engine noclones rc_engine_noclones)
add_test(NAME engine_clones_agree
  COMMAND sh -c "set -e; d=engine_clones_agree.out; rm -rf $d; \
for s in system1 hop_sequence; do \
  for v in cloned noclones; do \
    mkdir -p $d/$s.$v; \
    $<TARGET_FILE_DIR:run_scene_cloned>/run_scene_$v '${CMAKE_SOURCE_DIR}/scenes/'$s.yaml $d/$s.$v; \
  done; \
  for f in history.csv snapshots.rcs summary.json; do cmp $d/$s.cloned/$f $d/$s.noclones/$f; done; \
done")
set_tests_properties(engine_clones_agree PROPERTIES WORKING_DIRECTORY ${CMAKE_BINARY_DIR})

# The snapshot format's one field table (snapshot/snapshot_fields.h): the
# field tables of docs/formats.md must be the ones snap_doc writes from it.
add_executable(snap_doc snap_doc.c)
target_link_libraries(snap_doc PRIVATE rc_snapshot)
target_compile_options(snap_doc PRIVATE ${RC_WARNINGS})
add_test(NAME snapshot_docs COMMAND snap_doc --check ${CMAKE_SOURCE_DIR}/docs/formats.md)

# Both codec paths (records copied whole, and field by field through the
# tables as on a big-endian host) read and write a stream with obstacles,
# contacts and several hops to the same bytes.
find_package(Threads REQUIRED)
add_library(rc_snapshot_portable STATIC ${CMAKE_SOURCE_DIR}/snapshot/snapshot.c)
target_include_directories(rc_snapshot_portable PUBLIC ${CMAKE_SOURCE_DIR}/engine)
target_compile_definitions(rc_snapshot_portable PRIVATE RC_SNAP_PORTABLE=1)
target_compile_options(rc_snapshot_portable PRIVATE ${RC_WARNINGS})
target_link_libraries(rc_snapshot_portable PUBLIC rc_base m Threads::Threads PRIVATE ZLIB::ZLIB)
rc_test_variants(snap_copy snap_copy.c default rc_snapshot portable rc_snapshot_portable)
add_test(NAME snapshot_copy_paths
  COMMAND sh -c "set -e; d=snapshot_copy_paths.out; rm -rf $d; mkdir -p $d; \
$<TARGET_FILE:rotochute> run '${CMAKE_SOURCE_DIR}/scenes/hop_sequence.yaml' --out $d/run --no-history 2>/dev/null; \
for v in default portable; do \
  $<TARGET_FILE_DIR:snap_copy_default>/snap_copy_$v $d/run/snapshots.rcs $d/$v.rcs; \
  cmp $d/run/snapshots.rcs $d/$v.rcs; \
done")
set_tests_properties(snapshot_copy_paths PROPERTIES WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
