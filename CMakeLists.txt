cmake_minimum_required(VERSION 3.25)
project(rotochute VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(ROTOCHUTE_WERROR "Treat warnings as errors" OFF)
# ON (or address): AddressSanitizer + UndefinedBehaviorSanitizer; thread:
# ThreadSanitizer (.ci/run runs the sweep, render-worker and shaping tests under it).
set(ROTOCHUTE_SANITIZE OFF CACHE STRING "OFF, ON (ASan + UBSan) or thread (TSan)")
option(ROTOCHUTE_FUZZ "Build the libFuzzer targets of fuzz/ (clang; instruments everything, ASan + UBSan)" OFF)
option(ROTOCHUTE_WITH_MPI "Spread sweeps over MPI ranks when MPI is found" ON)

# The warning set (documented in README "Building"): -Wconversion is on for
# our own code; -Wdouble-promotion is off (float<->double is deliberate in GL).
set(RC_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wstrict-prototypes
    -Wmissing-prototypes -Wpointer-arith -Wvla -Wformat=2 -Wundef)
if(ROTOCHUTE_WERROR)
  list(APPEND RC_WARNINGS -Werror)
endif()
add_compile_definitions(_POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
# Bit-for-bit determinism: no contraction of a*b+c into FMA behind our back.
add_compile_options(-ffp-contract=off)
if(ROTOCHUTE_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
  # the per-CPU clones' ifunc resolvers run before TSan's runtime is up
  add_compile_definitions(RC_NO_CLONES)
elseif(ROTOCHUTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(ROTOCHUTE_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ROTOCHUTE_FUZZ needs clang (-DCMAKE_C_COMPILER=clang-14)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # lets mutated snapshot streams past their CRCs (snapshot/snapshot.c)
  add_compile_definitions(FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML REQUIRED IMPORTED_TARGET yaml-0.1)

set(RC_ASSET_DIR "${CMAKE_SOURCE_DIR}/assets" CACHE PATH "Where the hull assets live")

enable_testing()

# One-way layering, as CMake facts:
#   rc_base (C library only) <- everything below
#   rc_numerics (libm only)  <- rc_studies, rc_calib  (optimisers and fits)
#   rc_snapshot (snapshot/: the stream format, zlib only)
#                <- rc_engine            (engine: no graphics, video or PDF)
#   rc_snapshot  <- rc_render            (render never links rc_engine)
#                   rc_reports           (reports never links rc_engine)
#   rc_studies, rc_calib: clients of the engine API (rotochute.h);
#                   rc_calib links neither rc_studies nor MPI.
#   rc_regress links engine, render and reports (a client, like cli).
#   rotochute (cli) links all of them.
#
# Each library's public headers are the ones it names in rc_public_headers:
# linked into build/include/<library>/, its only PUBLIC include folder, so
# that a client sees them and nothing else of the library's folder (the
# renderer cannot include engine/model.h; test layout_boundaries checks).
# Tests, benchmarks and fuzzers are white-box: they add the source folders.
function(rc_public_headers target)
  set(dir ${CMAKE_BINARY_DIR}/include/${target})
  file(MAKE_DIRECTORY ${dir})
  foreach(h ${ARGN})
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${h} ${dir}/${h} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC ${dir} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()
set(RC_SOURCE_FOLDERS base numerics snapshot engine studies calib render reports regress cli)

add_subdirectory(base)
add_subdirectory(numerics)
add_subdirectory(snapshot)
add_subdirectory(engine)
add_subdirectory(studies)
add_subdirectory(calib)
add_subdirectory(render)
add_subdirectory(reports)
add_subdirectory(regress)
add_subdirectory(cli)
add_subdirectory(assets)
add_subdirectory(tests)
add_subdirectory(bench)
if(ROTOCHUTE_FUZZ)
  add_subdirectory(fuzz)
endif()
