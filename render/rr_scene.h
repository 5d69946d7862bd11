/* rr_scene.h - drawing one frame of the hop into an off-screen MSAA FBO:
 * sky, ground grid, obstacles, vehicle, rotors, IM, path, touchdown, wind,
 * contacts; a directional light with a shadow map. */
#ifndef RR_SCENE_H
#define RR_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "rr_camera.h"
#include "rr_track.h"
#include "snapshot.h"

typedef struct rr_scene rr_scene;

typedef struct rr_scene_opts {
    int width, height;      /* image size */
    int msaa;               /* samples; <= 1 = no anti-aliasing */
    int shadow_size;        /* shadow map texels a side; 0 = no shadows */
    int fxaa;               /* with msaa <= 1: FXAA post-process instead */
    int fxaa_threads;       /* 1 or 2 threads for that filter (same bytes) */
    int fxaa_lanes;         /* its vector width: 0 the widest the CPU has, 4 (same bytes) */
    const char *assets_dir; /* hull_visual.obj and hull_visual_lod.obj; NULL or
                             * "" = the build's RC_ASSET_DIR */
    int px_scale;           /* image pixels per output pixel (a supersampled
                        * reference: 4); what is sized in pixels (grid lines,
                        * the level of detail) is sized in output pixels; 0 = 1 */
} rr_scene_opts;

/* Needs a current GL context (rr_gl_create). */
rr_scene *rr_scene_create(const rc_snap_header *h, const rr_track *tr, const rr_scene_opts *o,
                          char *err, size_t errlen);
void rr_scene_destroy(rr_scene *s);
/* Per frame: the shadow pass for frame f. */
void rr_scene_prepare(rr_scene *s, const rc_snap_frame *f);
/* Draws frame f (prepared) into the view's viewport. */
void rr_scene_draw_view(rr_scene *s, const rc_snap_frame *f, const rr_view *v);
/* The vehicle's bounding box at frame f projected into view v: image pixels
 * (x0, y0, x1, y1), top-left origin; the whole view if part of it is behind
 * the eye. */
void rr_scene_vehicle_rect(rr_scene *s, const rc_snap_frame *f, const rr_view *v, double r[4]);
/* Resolves the multisampled image and reads it back: BGRA, top row first,
 * stride = 4 * width.  The buffer belongs to the scene. */
uint8_t *rr_scene_finish(rr_scene *s, int *stride);
/* Samples actually used. */
int rr_scene_samples(const rr_scene *s);

#endif
