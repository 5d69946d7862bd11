/* rr_scene_priv.h - the scene's state, shared by its set-up
 * (rr_scene_setup.c: programs, meshes, framebuffers) and its drawing
 * (rr_scene.c: the shadow pass, a view, the read-back).  Private to the two. */
#ifndef RR_SCENE_PRIV_H
#define RR_SCENE_PRIV_H

#include <string.h>

#include "rr_fxaa.h"
#include "rr_gl.h"
#include "rr_markers.h"
#include "rr_mesh.h"
#include "rr_scene.h"
#include "rr_shadow.h"

/* Below this many pixels across, the vehicle is drawn from the level of
 * detail: 32 steps around its 12.4 cm radius stay within 0.6 mm of the
 * circle, under a pixel at that size. */
enum { LOD_PIXELS = 400 };

typedef struct prog_lit {
    GLuint id;
    GLint model, nmat, vp, light, color, ldir, eye, mode, shadow, fade, px, fog;
} prog_lit;

/* Where a shadow can fall on the ground: one convex polygon per caster (the
 * vehicle, each obstacle), clipped to the shadow map. */
#define GROUND_NPOLY (1 + RC_SNAP_MAX_OBSTACLES)

struct rr_scene {
    rr_scene_opts o;
    int samples;
    const rc_snap_header *h;
    const rr_track *tr;
    prog_lit lit, obs, obs_ns, grd;
    GLint grd_amb, grd_diff;
    /* the ground outside the shadow polygons: the same shader compiled
     * without the shadow tap (llvmpipe runs both sides of a branch, so a
     * uniform switch would still pay for the fetch) */
    prog_lit grd_ns;
    GLint grd_ns_amb, grd_ns_diff;
    /* the ground: its square (vertices 0-3), then this frame's shadow
     * polygons (fans of up to RR_SHADOW_POLY_MAX vertices each) */
    GLuint gq_vao, gq_vbo;
    GLuint depth_prog, dp_model, dp_light;
    GLuint sky_prog, sky_vao;
    GLint sky_f, sky_r, sky_u, sky_t, sky_poly;
    GLuint fbo_ms, rb_color, rb_depth, fbo_res, rb_res;
    GLuint fbo_shadow, tex_shadow;
    uint8_t *raw; /* --aa fxaa: the read-back image before the filter */
    rr_fxaa *fxaa;
    double gx[2], gy[2]; /* the ground's extent */
    int n_poly, poly_first[GROUND_NPOLY], poly_count[GROUND_NPOLY];
    rr_mesh base, cushion, cage, cyl, cone, sphere, box, disc, path;
    rr_mesh lod_base, lod_cushion, lod_cage; /* hull_visual_lod.obj */
    int have_path;
    /* path_kept[k]: how many of the first k path samples are rings of the
     * tube (rr_track_simplify: the chords between rings stay within 0.25 mm
     * of every sample; a ballistic arc needs few, and the rocking and rest
     * would otherwise be thousands of triangles on a few pixels) */
    size_t *path_kept;
    /* the shadow casters' bounds, for the ground's shadow polygons: the
     * vehicle's in body axes about its mesh origin (hull, cage, rotors),
     * each obstacle's in inertial axes */
    rr_box3 veh_body;
    rr_box3 obst_box[RC_SNAP_MAX_OBSTACLES];
    /* obstacle i can receive a shadow from another obstacle (obst_static)
     * or, this frame, from the vehicle (obst_taps): only then is it drawn
     * with the shadow taps (a convex obstacle does not shadow itself
     * beyond its unlit side, which the taps leave unlit anyway) */
    int obst_static[RC_SNAP_MAX_OBSTACLES], obst_taps[RC_SNAP_MAX_OBSTACLES];
    rr_mat4 light_vp;  /* the shadow pass's view-projection */
    rr_mat4 light_tex; /* the same into texture space, [0,1]^3, for the taps */
    double ldir[3];
    uint8_t *pixels;
    /* contact markers: CPU-built batches (one per colour), one draw each */
    rr_markers mk;
    GLuint cb_vao[5], cb_vbo[5], cb_ebo[5];
    double cb_time;
    int cb_valid;
    /* per-frame vehicle pose */
    double R[9], t[3];
};

/* Inertial bounds of the vehicle at its current pose (R, t). */
static inline void vehicle_box(const rr_scene *s, rr_box3 *b)
{
    rr_box_posed(&s->veh_body, s->R, s->t, b);
}

/* A ground vertex: position (x, y, 0), normal up (z is down). */
static inline void ground_vertex(float *v, double x, double y)
{
    const float vk[6] = {(float)x, (float)y, 0, 0, 0, -1};
    memcpy(v, vk, sizeof vk);
}

#endif
