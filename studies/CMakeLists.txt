# librc_studies: study files, the sweep runner and the trajectory shaping
# (docs/studies.md), on the optimisers and fits of rc_numerics.
add_library(rc_studies STATIC study.c sweep.c sweep_cache.c sweep_write.c breakeven.c sweep_mpi.c sweep_order.c
            shape.c settle_share.c)
rc_public_headers(rc_studies studies.h shape.h)
target_compile_options(rc_studies PRIVATE ${RC_WARNINGS})
find_package(Threads REQUIRED)
target_link_libraries(rc_studies PUBLIC rc_engine rc_numerics Threads::Threads m PRIVATE PkgConfig::YAML)

set(RC_STUDIES_MPI OFF)
if(ROTOCHUTE_WITH_MPI)
  find_package(MPI COMPONENTS C QUIET)
  if(MPI_C_FOUND)
    target_link_libraries(rc_studies PUBLIC MPI::MPI_C)
    target_compile_definitions(rc_studies PRIVATE RC_HAVE_MPI=1)
    set(RC_STUDIES_MPI ON)
  endif()
endif()
set(RC_STUDIES_MPI ${RC_STUDIES_MPI} CACHE INTERNAL "rc_studies built with MPI")
message(STATUS "rc_studies: MPI ${RC_STUDIES_MPI}")

