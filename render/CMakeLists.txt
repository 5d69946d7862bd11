# render/: owned by the renderer (issue 5).  Snapshot stream -> MP4 / PNG.
# Links rc_snapshot, OSMesa (llvmpipe), FFmpeg, libpng, cairo - never rc_engine.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libavfilter)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)

add_library(rc_render STATIC
  rr_gl.c rr_math.c rr_mesh.c rr_shaders.c rr_shadow.c rr_markers.c rr_scene_setup.c rr_track.c rr_timemap.c rr_camera.c rr_scene.c rr_hud.c rr_fxaa.c rr_yuv.c
  rr_encoder.c rr_gif.c rr_png.c rr_render.c)
rc_public_headers(rc_render rc_render.h rr_encoder.h rc_render_process.h)
target_compile_options(rc_render PRIVATE ${RC_WARNINGS})
# the CPU anti-aliasing filter runs over every pixel of every frame
set_source_files_properties(rr_fxaa.c rr_yuv.c PROPERTIES COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
target_compile_definitions(rc_render PRIVATE RC_ASSET_DIR="${RC_ASSET_DIR}")
target_link_libraries(rc_render PUBLIC rc_snapshot rc_base
  PRIVATE PkgConfig::OSMESA PkgConfig::FFMPEG PkgConfig::PNG PkgConfig::CAIRO m Threads::Threads)
