# The snapshot stream: the one interface between engine and consumers (zlib
# only for the CRC32 of its blocks; a thread of its own writes the blocks).
add_library(rc_snapshot STATIC snapshot.c)
rc_public_headers(rc_snapshot snapshot.h)
target_compile_options(rc_snapshot PRIVATE ${RC_WARNINGS})
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(rc_snapshot PUBLIC rc_base m Threads::Threads PRIVATE ZLIB::ZLIB)

