/* rr_scene_setup.c - the scene's GL resources (see rr_scene.h): the
 * programs, the meshes (hull, level of detail, primitives, ground, path,
 * contact markers' buffers), the framebuffers and the shadow map. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rr_math.h"
#include "rr_scene_priv.h"
#include "rr_shaders.h"

#ifndef RC_ASSET_DIR
#define RC_ASSET_DIR "assets"
#endif

static void lit_locs(prog_lit *p)
{
    p->model = glGetUniformLocation(p->id, "u_model");
    p->fade = glGetUniformLocation(p->id, "u_fade");
    p->px = glGetUniformLocation(p->id, "u_px");
    p->nmat = glGetUniformLocation(p->id, "u_nmat");
    p->vp = glGetUniformLocation(p->id, "u_vp");
    p->light = glGetUniformLocation(p->id, "u_light");
    p->color = glGetUniformLocation(p->id, "u_color");
    p->ldir = glGetUniformLocation(p->id, "u_ldir");
    p->eye = glGetUniformLocation(p->id, "u_eye");
    p->fog = glGetUniformLocation(p->id, "u_fog");
    p->mode = glGetUniformLocation(p->id, "u_mode");
    p->shadow = glGetUniformLocation(p->id, "u_shadow");
}

static int upload(rr_mesh *g, rr_cpu_mesh *m)
{
    int r = rr_mesh_upload(g, m);
    rr_cpu_free(m);
    return r != 0;
}

static int fbo_complete(char *err, size_t errlen, const char *what)
{
    GLenum st = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (st != GL_FRAMEBUFFER_COMPLETE) {
        snprintf(err, errlen, "%s framebuffer incomplete (0x%x)", what, (unsigned)st);
        return -1;
    }
    return 0;
}

/* Compiles fragment shader fs (no #version line) with SHADOWS and MATTE
 * defined as given, links it with vs, and looks up its uniforms. */
static int variant(prog_lit *p, const char *vs, const char *fs, int shadows, int matte, char *err,
                   size_t errlen)
{
    char src[4096];
    snprintf(src, sizeof src, "#version 330 core\n#define SHADOWS %d\n#define MATTE %d\n%s",
             shadows, matte, fs);
    p->id = rr_gl_program(vs, src, err, errlen);
    if (!p->id)
        return -1;
    lit_locs(p);
    return 0;
}

/* The programs: the lit shader (vehicle; obstacles with and without the
 * shadow taps), the ground with and without them, the depth pass, the sky. */
static int make_programs(rr_scene *s, char *err, size_t errlen)
{
    int sh = s->o.shadow_size > 0;
    if (variant(&s->lit, RR_VS_LIT, RR_FS_LIT, sh, 0, err, errlen) ||
        variant(&s->obs, RR_VS_LIT, RR_FS_LIT, sh, 1, err, errlen) ||
        variant(&s->obs_ns, RR_VS_LIT, RR_FS_LIT, 0, 1, err, errlen) ||
        variant(&s->grd, RR_VS_GROUND, RR_FS_GROUND, 1, 0, err, errlen) ||
        variant(&s->grd_ns, RR_VS_GROUND, RR_FS_GROUND, 0, 0, err, errlen))
        return -1;
    s->grd_amb = glGetUniformLocation(s->grd.id, "u_amb");
    s->grd_diff = glGetUniformLocation(s->grd.id, "u_diff");
    s->grd_ns_amb = glGetUniformLocation(s->grd_ns.id, "u_amb");
    s->grd_ns_diff = glGetUniformLocation(s->grd_ns.id, "u_diff");
    s->depth_prog = rr_gl_program(RR_VS_DEPTH, RR_FS_DEPTH, err, errlen);
    if (!s->depth_prog)
        return -1;
    s->dp_model = (GLuint)glGetUniformLocation(s->depth_prog, "u_model");
    s->dp_light = (GLuint)glGetUniformLocation(s->depth_prog, "u_light");
    s->sky_prog = rr_gl_program(RR_VS_SKYPOLY, RR_FS_SKY, err, errlen);
    if (!s->sky_prog)
        return -1;
    s->sky_f = glGetUniformLocation(s->sky_prog, "u_f");
    s->sky_r = glGetUniformLocation(s->sky_prog, "u_r");
    s->sky_u = glGetUniformLocation(s->sky_prog, "u_u");
    s->sky_t = glGetUniformLocation(s->sky_prog, "u_t");
    s->sky_poly = glGetUniformLocation(s->sky_prog, "u_poly");
    glGenVertexArrays(1, &s->sky_vao);
    return 0;
}

/* The vehicle's bounds in body axes: hull, cage, and the rotor discs about
 * the hub (any tilt, both rotors), grown by 5 mm. */
static void vehicle_bounds(rr_scene *s, const rr_hull *hull)
{
    rr_box3 vb;
    rr_box_empty(&vb);
    const rr_cpu_mesh *hm[3] = {&hull->base, &hull->cushion, &hull->cage};
    for (int k = 0; k < 3; k++)
        for (size_t i = 0; i < hm[k]->nv; i++) {
            const float *q = hm[k]->v + 6 * i;
            const double pq[3] = {q[0], q[1], q[2]};
            rr_box_point(&vb, pq, 0);
        }
    rr_box_point(&vb, s->h->rotor_hub_F_m, s->h->rotor_radius_m + 0.02);
    for (int i = 0; i < 3; i++) {
        s->veh_body.lo[i] = vb.lo[i] - 0.005;
        s->veh_body.hi[i] = vb.hi[i] + 0.005;
    }
}

/* Loads hull_visual.obj (full: also the vehicle's bounds) or
 * hull_visual_lod.obj from the assets folder and uploads its groups;
 * -1 with err when it cannot be read, 1 when out of memory. */
static int load_hull(rr_scene *s, int lod, char *err, size_t errlen)
{
    const char *dir = s->o.assets_dir && *s->o.assets_dir ? s->o.assets_dir : RC_ASSET_DIR;
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, lod ? "hull_visual_lod.obj" : "hull_visual.obj");
    rr_hull hull;
    if (rr_hull_load(path, 0.0018, &hull, err, errlen) != 0)
        return -1;
    if (!lod)
        vehicle_bounds(s, &hull);
    int bad = 0;
    bad |= upload(lod ? &s->lod_base : &s->base, &hull.base);
    bad |= upload(lod ? &s->lod_cushion : &s->cushion, &hull.cushion);
    bad |= upload(lod ? &s->lod_cage : &s->cage, &hull.cage);
    return bad;
}

/* The ground, 300 m square around the launch point, and room for the
 * shadow polygons (vertices per frame, ground_update). */
static void make_ground(rr_scene *s)
{
    double cx = s->tr->launch_xyz[0], cy = s->tr->launch_xyz[1], E = 150;
    glGenVertexArrays(1, &s->gq_vao);
    glBindVertexArray(s->gq_vao);
    glGenBuffers(1, &s->gq_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, s->gq_vbo);
    glBufferData(GL_ARRAY_BUFFER, (4 + GROUND_NPOLY * RR_SHADOW_POLY_MAX) * 6 * sizeof(float), NULL,
                 GL_STREAM_DRAW);
    rr_vertex_layout();
    glBindVertexArray(0);
    s->gx[0] = cx - E;
    s->gx[1] = cx + E;
    s->gy[0] = cy - E;
    s->gy[1] = cy + E;
    float sq[4 * 6];
    ground_vertex(sq, s->gx[0], s->gy[0]);
    ground_vertex(sq + 6, s->gx[1], s->gy[0]);
    ground_vertex(sq + 12, s->gx[1], s->gy[1]);
    ground_vertex(sq + 18, s->gx[0], s->gy[1]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof sq, sq);
}

/* The CG path's tube over its rings (rr_track_simplify); 1 when out of
 * memory. */
static int make_path(rr_scene *s)
{
    const rr_track *tr = s->tr;
    if (tr->n < 2)
        return 0;
    double *kept = malloc(3 * tr->n * sizeof *kept);
    s->path_kept = malloc((tr->n + 1) * sizeof *s->path_kept);
    if (!kept || !s->path_kept) {
        free(kept);
        return 1;
    }
    int bad = 0;
    size_t nk = rr_track_simplify(tr->pos, tr->n, kept, s->path_kept);
    if (nk >= 2) {
        rr_cpu_mesh m;
        memset(&m, 0, sizeof m);
        rr_prim_tube(&m, kept, nk, 0.004, 6);
        bad |= upload(&s->path, &m);
        s->have_path = 1;
    }
    free(kept);
    return bad;
}

/* Meshes: the hull and its level of detail, the primitives, the ground,
 * the path, the contact markers' templates and their buffers. */
static int make_meshes(rr_scene *s, char *err, size_t errlen)
{
    int r = load_hull(s, 0, err, errlen);
    if (r >= 0)
        r |= load_hull(s, 1, err, errlen);
    if (r < 0)
        return -1;
    int bad = r;
    rr_cpu_mesh m;
    memset(&m, 0, sizeof m);
    rr_prim_cylinder(&m, 16, 1);
    bad |= upload(&s->cyl, &m);
    rr_prim_cone(&m, 16);
    bad |= upload(&s->cone, &m);
    rr_prim_sphere(&m, 20, 12);
    bad |= upload(&s->sphere, &m);
    rr_prim_box(&m);
    bad |= upload(&s->box, &m);
    rr_prim_disc(&m, 48);
    bad |= upload(&s->disc, &m);
    make_ground(s);
    bad |= make_path(s);
    if (rr_markers_init(&s->mk) != 0)
        bad = 1;
    glGenVertexArrays(5, s->cb_vao);
    glGenBuffers(5, s->cb_vbo);
    glGenBuffers(5, s->cb_ebo);
    for (int k = 0; k < 5; k++) {
        glBindVertexArray(s->cb_vao[k]);
        glBindBuffer(GL_ARRAY_BUFFER, s->cb_vbo[k]);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s->cb_ebo[k]);
        rr_vertex_layout();
    }
    glBindVertexArray(0);
    if (bad) {
        snprintf(err, errlen, "out of memory building the scene meshes");
        return -1;
    }
    return 0;
}

/* The shadow map: a depth texture with hardware comparison (2x2 PCF with
 * GL_LINEAR) and its framebuffer. */
static int make_shadow_map(rr_scene *s, char *err, size_t errlen)
{
    int n = s->o.shadow_size;
    glGenTextures(1, &s->tex_shadow);
    glBindTexture(GL_TEXTURE_2D, s->tex_shadow);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, n, n, 0, GL_DEPTH_COMPONENT,
                 GL_UNSIGNED_INT, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    /* outside the map: depth 1, so a tap there is lit */
    const float border[4] = {1, 1, 1, 1};
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glGenFramebuffers(1, &s->fbo_shadow);
    glBindFramebuffer(GL_FRAMEBUFFER, s->fbo_shadow);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, s->tex_shadow, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    return fbo_complete(err, errlen, "shadow");
}

/* Multisampled colour + depth/stencil, a single-sample resolve target, the
 * FXAA buffers, the shadow map. */
static int make_framebuffers(rr_scene *s, char *err, size_t errlen)
{
    const rr_scene_opts *o = &s->o;
    GLint maxs = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &maxs);
    s->samples = o->msaa > 1 ? (o->msaa < maxs ? o->msaa : maxs) : 0;
    glGenFramebuffers(1, &s->fbo_ms);
    glBindFramebuffer(GL_FRAMEBUFFER, s->fbo_ms);
    if (s->samples == 0 && o->fxaa) { /* filtered on the CPU after the read-back */
        s->raw = malloc((size_t)o->width * (size_t)o->height * 4);
        s->fxaa = rr_fxaa_create(o->width, o->height, o->fxaa_threads, o->fxaa_lanes);
        if (!s->raw || !s->fxaa) {
            snprintf(err, errlen, "out of memory");
            return -1;
        }
    }
    glGenRenderbuffers(1, &s->rb_color);
    glBindRenderbuffer(GL_RENDERBUFFER, s->rb_color);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s->samples, GL_RGBA8, o->width, o->height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s->rb_color);
    glGenRenderbuffers(1, &s->rb_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, s->rb_depth);
    /* with stencil: the ground's shadow polygons mark their pixels (draw_ground) */
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, s->samples, GL_DEPTH24_STENCIL8, o->width,
                                     o->height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER,
                              s->rb_depth);
    if (fbo_complete(err, errlen, "multisampled") != 0)
        return -1;
    glGenFramebuffers(1, &s->fbo_res);
    glBindFramebuffer(GL_FRAMEBUFFER, s->fbo_res);
    glGenRenderbuffers(1, &s->rb_res);
    glBindRenderbuffer(GL_RENDERBUFFER, s->rb_res);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, o->width, o->height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s->rb_res);
    if (fbo_complete(err, errlen, "resolve") != 0)
        return -1;
    if (o->shadow_size > 0 && make_shadow_map(s, err, errlen) != 0)
        return -1;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return 0;
}

rr_scene *rr_scene_create(const rc_snap_header *h, const rr_track *tr, const rr_scene_opts *o,
                          char *err, size_t errlen)
{
    rr_scene *s = calloc(1, sizeof *s);
    if (!s) {
        snprintf(err, errlen, "out of memory");
        return NULL;
    }
    s->o = *o;
    s->h = h;
    s->tr = tr;
    s->pixels = malloc((size_t)o->width * (size_t)o->height * 4);
    if (!s->pixels) {
        snprintf(err, errlen, "out of memory");
        goto fail;
    }
    if (make_programs(s, err, errlen) != 0 || make_meshes(s, err, errlen) != 0)
        goto fail;
    for (uint32_t i = 0; i < h->n_obstacles && i < RC_SNAP_MAX_OBSTACLES; i++)
        rr_box_obstacle(&h->obstacles[i], &s->obst_box[i]);
    if (make_framebuffers(s, err, errlen) != 0)
        goto fail;
    /* the sun: high, from behind-right of the side camera */
    s->ldir[0] = RR_SUN_X;
    s->ldir[1] = RR_SUN_Y;
    s->ldir[2] = RR_SUN_Z;
    rr_v3_normalize(s->ldir);
    for (uint32_t i = 0; i < h->n_obstacles && i < RC_SNAP_MAX_OBSTACLES; i++)
        for (uint32_t j = 0; j < h->n_obstacles && j < RC_SNAP_MAX_OBSTACLES; j++)
            if (j != i && rr_shadow_reaches(s->ldir, &s->obst_box[j], &s->obst_box[i]))
                s->obst_static[i] = 1;
    GLenum e = glGetError();
    if (e != GL_NO_ERROR) {
        snprintf(err, errlen, "OpenGL error 0x%x while setting up the scene", (unsigned)e);
        goto fail;
    }
    return s;
fail:
    rr_scene_destroy(s);
    return NULL;
}

void rr_scene_destroy(rr_scene *s)
{
    if (!s)
        return;
    rr_mesh *ms[] = {&s->base, &s->cushion, &s->cage, &s->cyl,      &s->cone,        &s->sphere,
                     &s->box,  &s->disc,    &s->path, &s->lod_base, &s->lod_cushion, &s->lod_cage};
    for (size_t i = 0; i < sizeof ms / sizeof ms[0]; i++)
        rr_mesh_free(ms[i]);
    if (s->lit.id)
        glDeleteProgram(s->lit.id);
    if (s->obs.id)
        glDeleteProgram(s->obs.id);
    if (s->obs_ns.id)
        glDeleteProgram(s->obs_ns.id);
    if (s->grd.id)
        glDeleteProgram(s->grd.id);
    if (s->grd_ns.id)
        glDeleteProgram(s->grd_ns.id);
    if (s->gq_vao)
        glDeleteVertexArrays(1, &s->gq_vao);
    if (s->gq_vbo)
        glDeleteBuffers(1, &s->gq_vbo);
    if (s->depth_prog)
        glDeleteProgram(s->depth_prog);
    if (s->sky_prog)
        glDeleteProgram(s->sky_prog);
    if (s->sky_vao)
        glDeleteVertexArrays(1, &s->sky_vao);
    GLuint fb[] = {s->fbo_ms, s->fbo_res, s->fbo_shadow};
    GLuint rb[] = {s->rb_color, s->rb_depth, s->rb_res};
    for (int i = 0; i < 3; i++) {
        if (fb[i])
            glDeleteFramebuffers(1, &fb[i]);
        if (rb[i])
            glDeleteRenderbuffers(1, &rb[i]);
    }
    if (s->tex_shadow)
        glDeleteTextures(1, &s->tex_shadow);
    if (s->cb_vao[0]) {
        glDeleteVertexArrays(5, s->cb_vao);
        glDeleteBuffers(5, s->cb_vbo);
        glDeleteBuffers(5, s->cb_ebo);
    }
    rr_markers_free(&s->mk);
    free(s->path_kept);
    free(s->raw);
    rr_fxaa_destroy(s->fxaa);
    free(s->pixels);
    free(s);
}

int rr_scene_samples(const rr_scene *s)
{
    return s->samples;
}
