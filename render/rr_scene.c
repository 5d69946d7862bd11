/* rr_scene.c - the 3-D picture (see rr_scene.h): the shadow pass, drawing a
 * view, the read-back; the resources are made in rr_scene_setup.c.
 * Inertial frame, z down. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rr_math.h"
#include "rr_scene_priv.h"
#include "rr_shaders.h"

/* ---- drawing helpers ---------------------------------------------------- */

typedef struct draw_ctx {
    rr_scene *s;
    int depth_pass;
    int lod;              /* the vehicle's level of detail */
    const prog_lit *prog; /* the colour pass's program (bound) */
} draw_ctx;

/* Draws mesh g with x -> R*(s.*x) + t in the current pass. */
static void draw(draw_ctx *c, const rr_mesh *g, const double R[9], const double t[3],
                 const double sc[3], const float rgba[4], int mode)
{
    rr_mat4 M = rr_mat4_model(R, t, sc);
    if (c->depth_pass) {
        glUniformMatrix4fv((GLint)c->s->dp_model, 1, GL_FALSE, M.m);
    } else {
        float nm[9];
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) {
                double v = R ? R[i * 3 + j] : (i == j ? 1.0 : 0.0);
                double k = sc ? sc[j] : 1.0;
                nm[j * 3 + i] = (float)(v / (k != 0 ? k : 1.0));
            }
        glUniformMatrix4fv(c->prog->model, 1, GL_FALSE, M.m);
        glUniformMatrix3fv(c->prog->nmat, 1, GL_FALSE, nm);
        glUniform4fv(c->prog->color, 1, rgba);
        glUniform1i(c->prog->mode, mode);
    }
    rr_mesh_draw(g);
}

/* Body-fixed part: local rotation Rl, offset tl (body), scale sc. */
static void draw_body(draw_ctx *c, const rr_mesh *g, const double Rl[9], const double tl[3],
                      const double sc[3], const float rgba[4])
{
    double R[9], t[3];
    if (Rl)
        rr_m3_mul(c->s->R, Rl, R);
    else
        memcpy(R, c->s->R, sizeof R);
    double tb[3] = {0, 0, 0};
    if (tl)
        rc_mv(c->s->R, tl, tb);
    for (int i = 0; i < 3; i++)
        t[i] = c->s->t[i] + tb[i];
    draw(c, g, R, t, sc, rgba, RR_M_LIT);
}

/* A cylinder from a to b (world) of radius r. */
static void draw_segment(draw_ctx *c, const double a[3], const double b[3], double r,
                         const float rgba[4], int mode)
{
    double d[3], R[9];
    rr_v3_sub(b, a, d);
    double L = rr_v3_norm(d);
    if (L < 1e-6)
        return;
    rr_basis_from_z(d, R);
    const double sc[3] = {r, r, L};
    draw(c, &c->s->cyl, R, a, sc, rgba, mode);
}

static void draw_arrow(draw_ctx *c, const double a[3], const double vec[3], double r,
                       const float rgba[4])
{
    double L = rr_v3_norm(vec);
    if (L < 0.004) /* below ~0.1 N: not worth a draw call */
        return;
    double head = fmin(0.3 * L, 5 * r);
    double b[3], R[9];
    for (int i = 0; i < 3; i++)
        b[i] = a[i] + vec[i] * (L - head) / L;
    draw_segment(c, a, b, r, rgba, RR_M_LIT);
    rr_basis_from_z(vec, R);
    const double sc[3] = {2.2 * r, 2.2 * r, head};
    draw(c, &c->s->cone, R, b, sc, rgba, RR_M_LIT);
}

static const float C_FOAM[4] = {0.90f, 0.90f, 0.86f, 1};
static const float C_CUSHION[4] = {0.93f, 0.45f, 0.16f, 1};
static const float C_CAGE[4] = {0.12f, 0.12f, 0.13f, 1};
static const float C_BLADE[4] = {0.08f, 0.08f, 0.09f, 1};
static const float C_HUB[4] = {0.35f, 0.35f, 0.38f, 1};
static const float C_IM[4] = {0.85f, 0.68f, 0.20f, 1};
static const float C_GROUND[4] = {0.45f, 0.56f, 0.36f, 1};
static const float C_OBST[4] = {0.68f, 0.64f, 0.58f, 1};
static const float C_PATH[4] = {0.95f, 0.15f, 0.55f, 1};
static const float C_TD[4] = {0.85f, 0.10f, 0.10f, 1};
static const float C_LAUNCH[4] = {0.25f, 0.25f, 0.80f, 1};
static const float C_WIND[4] = {0.10f, 0.75f, 0.85f, 1};
static const float C_STICK[4] = {0.10f, 0.85f, 0.20f, 1};
static const float C_SLIP[4] = {0.95f, 0.12f, 0.10f, 1};
static const float C_SEP[4] = {0.95f, 0.85f, 0.10f, 1};
static const float C_NORMAL[4] = {0.15f, 0.35f, 1.00f, 1};
static const float C_FRICTION[4] = {1.00f, 0.55f, 0.00f, 1};

/* The obstacles: all (taps < 0), or those drawn without (0) or with (1)
 * shadow taps this frame. */
static void draw_obstacles(draw_ctx *c, int taps)
{
    const rc_snap_header *h = c->s->h;
    for (uint32_t i = 0; i < h->n_obstacles && i < RC_SNAP_MAX_OBSTACLES; i++) {
        if (taps >= 0 && c->s->obst_taps[i] != taps)
            continue;
        const rc_snap_obstacle *ob = &h->obstacles[i];
        const double *p = ob->p;
        if (ob->kind == RC_OBS_PLANE) {
            double R[9], t[3];
            rr_basis_from_z(p + 3, R);
            double ext = p[6] > 0 ? p[6] : 40.0, th = 0.01;
            for (int k = 0; k < 3; k++)
                t[k] = p[k] - p[3 + k] * th; /* slab behind the face */
            const double sc[3] = {ext, ext, th};
            draw(c, &c->s->box, R, t, sc, C_OBST, RR_M_LIT);
        } else if (ob->kind == RC_OBS_BOX) {
            const double sc[3] = {p[3], p[4], p[5]};
            draw(c, &c->s->box, NULL, p, sc, C_OBST, RR_M_LIT);
        } else if (ob->kind == RC_OBS_CYLINDER) {
            const double t[3] = {p[0], p[1], p[4] - p[3]};
            const double sc[3] = {p[2], p[2], p[3]};
            draw(c, &c->s->cyl, NULL, t, sc, C_OBST, RR_M_LIT);
        }
    }
}

/* Solid parts of the vehicle (shadow casters). */
static void draw_vehicle(draw_ctx *c, const rc_snap_frame *f)
{
    const rc_snap_header *h = c->s->h;
    rr_scene *s = c->s;
    draw_body(c, c->lod ? &s->lod_base : &s->base, NULL, NULL, NULL, C_FOAM);
    draw_body(c, c->lod ? &s->lod_cushion : &s->cushion, NULL, NULL, NULL, C_CUSHION);
    /* the 1.8 mm tubes are a quarter of a shadow-map texel (6.8 mm): cast,
     * they only speckle the deck and the ground with aliasing noise */
    if (!c->depth_pass)
        draw_body(c, c->lod ? &s->lod_cage : &s->cage, NULL, NULL, NULL, C_CAGE);
    /* internal mass on its rod from the pivot */
    double a[3], b[3];
    const double scm[3] = {0.013, 0.013, 0.013};
    draw_body(c, &c->s->sphere, NULL, f->im_F_m, scm, C_IM);
    rc_mv(c->s->R, h->im_pivot_F_m, a);
    rc_mv(c->s->R, f->im_F_m, b);
    for (int i = 0; i < 3; i++) {
        a[i] += c->s->t[i];
        b[i] += c->s->t[i];
    }
    draw_segment(c, a, b, 0.0025, C_HUB, RR_M_LIT);
    /* rotor shaft and hubs; blades solid only when slow */
    double rt[9], Rx[9], Ry[9];
    double cp = cos(f->rotor_tilt_rad[0]), sp = sin(f->rotor_tilt_rad[0]);
    double ct = cos(f->rotor_tilt_rad[1]), st = sin(f->rotor_tilt_rad[1]);
    const double mx[9] = {1, 0, 0, 0, cp, -sp, 0, sp, cp};
    const double my[9] = {ct, 0, st, 0, 1, 0, -st, 0, ct};
    memcpy(Rx, mx, sizeof Rx);
    memcpy(Ry, my, sizeof Ry);
    rr_m3_mul(Rx, Ry, rt);
    const double *hub = h->rotor_hub_F_m;
    double sh0[3] = {hub[0], hub[1], hub[2] - 0.02};
    const double ssh[3] = {0.004, 0.004, 0.05};
    draw_body(c, &c->s->cyl, NULL, sh0, ssh, C_HUB);
    if (fabs(f->rotor_speed_rpm) < 600) {
        for (int j = 0; j < 2; j++) {
            double Rz[9], Rb[9], off[3], hp[3];
            rr_m3_rot_z(f->blade_angle_rad[j], Rz);
            rr_m3_mul(rt, Rz, Rb);
            const double local[3] = {0, 0, j == 0 ? -0.011 : 0.011};
            rc_mv(rt, local, off);
            for (int i = 0; i < 3; i++)
                hp[i] = hub[i] + off[i];
            const double sb[3] = {h->rotor_radius_m, 0.010, 0.0012};
            draw_body(c, &c->s->box, Rb, hp, sb, C_BLADE);
        }
    }
}

static void draw_translucent_rotors(draw_ctx *c, const rc_snap_frame *f)
{
    double rpm = fabs(f->rotor_speed_rpm);
    if (rpm < 600)
        return;
    const rc_snap_header *h = c->s->h;
    double cp = cos(f->rotor_tilt_rad[0]), sp = sin(f->rotor_tilt_rad[0]);
    double ct = cos(f->rotor_tilt_rad[1]), st = sin(f->rotor_tilt_rad[1]);
    const double Rx[9] = {1, 0, 0, 0, cp, -sp, 0, sp, cp};
    const double Ry[9] = {ct, 0, st, 0, 1, 0, -st, 0, ct};
    double rt[9];
    rr_m3_mul(Rx, Ry, rt);
    float k = (float)fmin(1.0, (rpm - 600) / 2400.0);
    const float cdisc[4] = {0.15f, 0.15f, 0.18f, 0.10f + 0.22f * k};
    const float cblade[4] = {0.08f, 0.08f, 0.09f, 0.55f - 0.25f * k};
    for (int j = 0; j < 2; j++) {
        double Rz[9], Rb[9], off[3], hp[3];
        const double local[3] = {0, 0, j == 0 ? -0.011 : 0.011};
        rc_mv(rt, local, off);
        for (int i = 0; i < 3; i++)
            hp[i] = h->rotor_hub_F_m[i] + off[i];
        rr_m3_rot_z(f->blade_angle_rad[j], Rz);
        rr_m3_mul(rt, Rz, Rb);
        const double sb[3] = {h->rotor_radius_m, 0.010, 0.0012};
        draw_body(c, &c->s->box, Rb, hp, sb, cblade);
        const double sd[3] = {h->rotor_radius_m, h->rotor_radius_m, 1};
        draw_body(c, &c->s->disc, rt, hp, sd, cdisc);
    }
}

/* The contact markers of frame f, built once per snapshot time and uploaded
 * (batches: rr_markers.h). */
static void build_contacts(rr_scene *s, const rc_snap_frame *f)
{
    if (s->cb_valid && s->cb_time == f->t_s)
        return;
    rr_markers_build(&s->mk, f);
    for (int k = 0; k < 5; k++) {
        glBindBuffer(GL_ARRAY_BUFFER, s->cb_vbo[k]);
        glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr)(s->mk.batch[k].nv * 6 * sizeof(float)),
                     s->mk.batch[k].v, GL_STREAM_DRAW);
        glBindVertexArray(s->cb_vao[k]);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, s->cb_ebo[k]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr)(s->mk.batch[k].ni * sizeof(uint32_t)),
                     s->mk.batch[k].idx, GL_STREAM_DRAW);
    }
    glBindVertexArray(0);
    s->cb_time = f->t_s;
    s->cb_valid = 1;
}

static void set_pose(rr_scene *s, const rc_snap_frame *f)
{
    rc_quat_to_dcm(f->quat, s->R);
    double off[3];
    rc_mv(s->R, f->cg_F_m, off);
    for (int i = 0; i < 3; i++)
        s->t[i] = f->cg_m[i] - off[i];
}

static void ground_update(rr_scene *s, const rr_box3 *vb, const double ctr[3], double E);

void rr_scene_prepare(rr_scene *s, const rc_snap_frame *f)
{
    set_pose(s, f);
    rr_box3 vb;
    vehicle_box(s, &vb);
    for (uint32_t i = 0; i < s->h->n_obstacles && i < RC_SNAP_MAX_OBSTACLES; i++)
        s->obst_taps[i] = s->o.shadow_size > 0 &&
                          (s->obst_static[i] || rr_shadow_reaches(s->ldir, &vb, &s->obst_box[i]));
    if (!s->o.shadow_size)
        return; /* the ground is its square alone (n_poly stays 0) */
    /* light frustum: a box around the vehicle's ground point, along the sun */
    double sm[3];
    rr_track_smooth_at(s->tr, f->t_s, sm);
    double ctr[3] = {sm[0], sm[1], 0}, eye[3];
    for (int i = 0; i < 3; i++)
        eye[i] = ctr[i] + 30 * s->ldir[i];
    const double up[3] = {1, 0, 0};
    rr_mat4 V = rr_mat4_lookat(eye, ctr, up);
    const double E = 3.5;
    rr_mat4 P = rr_mat4_ortho(-E, E, -E, E, 1, 60);
    s->light_vp = rr_mat4_mul(P, V);
    rr_mat4 B = rr_mat4_identity(); /* [-1,1] -> [0,1] */
    B.m[0] = B.m[5] = B.m[10] = 0.5f;
    B.m[12] = B.m[13] = B.m[14] = 0.5f;
    s->light_tex = rr_mat4_mul(B, s->light_vp);
    ground_update(s, &vb, ctr, E);
    glBindFramebuffer(GL_FRAMEBUFFER, s->fbo_shadow);
    glViewport(0, 0, s->o.shadow_size, s->o.shadow_size);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    glDisable(GL_CULL_FACE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    glUseProgram(s->depth_prog);
    glUniformMatrix4fv((GLint)s->dp_light, 1, GL_FALSE, s->light_vp.m);
    draw_ctx c = {s, 1, 1, NULL}; /* 7 m map, 6.8 mm texels: the LOD is exact enough */
    draw_obstacles(&c, -1);
    draw_vehicle(&c, f);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

/* Binds fb and sets the view's viewport; a full-image view leaves the
 * scissor off (llvmpipe's per-tile clears), a tile turns it on. */
static void bind_view(rr_scene *s, GLuint fb, const rr_view *v)
{
    glBindFramebuffer(GL_FRAMEBUFFER, fb);
    glViewport(v->x, v->y, v->w, v->h);
    glScissor(v->x, v->y, v->w, v->h);
    int full = v->x == 0 && v->y == 0 && v->w == s->o.width && v->h == s->o.height;
    if (full)
        glDisable(GL_SCISSOR_TEST);
    else
        glEnable(GL_SCISSOR_TEST);
}

static void ground_uniforms(rr_scene *s, const rr_view *v, const prog_lit *g, GLint amb, GLint diff)
{
    glUseProgram(g->id);
    rr_mat4 I = rr_mat4_identity();
    const float nm[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    glUniformMatrix4fv(g->model, 1, GL_FALSE, I.m);
    glUniformMatrix3fv(g->nmat, 1, GL_FALSE, nm);
    glUniformMatrix4fv(g->vp, 1, GL_FALSE, v->vp.m);
    glUniformMatrix4fv(g->light, 1, GL_FALSE, s->light_tex.m);
    glUniform4fv(g->color, 1, C_GROUND);
    glUniform1f(g->px, (float)(s->o.px_scale > 1 ? s->o.px_scale : 1));
    glUniform3f(g->eye, (float)v->eye[0], (float)v->eye[1], (float)v->eye[2]);
    glUniform1f(g->fog, (float)rr_fog_start(v));
    glUniform1i(g->shadow, 0);
    /* up normal (0,0,-1): hemisphere term 1 -> sky ambient */
    glUniform3f(amb, 0.42f, 0.46f, 0.54f);
    glUniform1f(diff, (float)(0.80 * fmax(-s->ldir[2], 0.0)));
}

/* The ground: the rectangle under the shadow map with the shadowed shader,
 * the ring around it without (outside the map the shadow term is 1 anyway,
 * so the picture is the same as one shadowed quad). */
static void draw_ground(rr_scene *s, const rr_view *v)
{
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, s->tex_shadow);
    glBindVertexArray(s->gq_vao);
    if (s->n_poly) {
        ground_uniforms(s, v, &s->grd, s->grd_amb, s->grd_diff);
        /* the polygons mark the pixels they draw in the stencil; the square
         * after them skips those (early stencil test: no shader there) */
        glEnable(GL_STENCIL_TEST);
        glStencilFunc(GL_ALWAYS, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
        for (int k = 0; k < s->n_poly; k++)
            glDrawArrays(GL_TRIANGLE_FAN, s->poly_first[k], s->poly_count[k]);
        glStencilFunc(GL_NOTEQUAL, 1, 0xff);
        glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    }
    ground_uniforms(s, v, &s->grd_ns, s->grd_ns_amb, s->grd_ns_diff);
    glDrawArrays(GL_TRIANGLE_FAN, 0, 4);
    glDisable(GL_STENCIL_TEST);
}

/* This frame's ground vertices after the square: one polygon per caster
 * (the vehicle at box vb, the obstacles) where its shadow can fall, with a
 * margin for the filter taps, within the shadow map's footprint (centre ctr,
 * half-side E) and the ground.  The polygons are drawn with the shadow taps;
 * everywhere else the shadow term is 1, and the shader without the taps
 * gives the same picture. */
static void ground_update(rr_scene *s, const rr_box3 *vb, const double ctr[3], double E)
{
    float buf[GROUND_NPOLY * RR_SHADOW_POLY_MAX * 6];
    int nv = 4, nb = 0; /* vertices in the buffer (after the square); in buf */
    s->n_poly = 0;
    {
        /* the map's footprint on the ground, within the ground */
        double lo[2], hi[2];
        rr_shadow_footprint(s->ldir, ctr, E, lo, hi);
        lo[0] = fmax(lo[0], s->gx[0]);
        hi[0] = fmin(hi[0], s->gx[1]);
        lo[1] = fmax(lo[1], s->gy[0]);
        hi[1] = fmin(hi[1], s->gy[1]);
        rr_box3 casters[GROUND_NPOLY];
        int nc = 0;
        casters[nc++] = *vb;
        for (uint32_t i = 0; i < s->h->n_obstacles && i < RC_SNAP_MAX_OBSTACLES; i++)
            casters[nc++] = s->obst_box[i];
        for (int c = 0; c < nc; c++) {
            double poly[RR_SHADOW_POLY_MAX][2];
            int n = rr_shadow_poly(s->ldir, &casters[c], 0.05, lo, hi, poly);
            if (n == 0)
                continue;
            s->poly_first[s->n_poly] = nv;
            s->poly_count[s->n_poly++] = n;
            for (int k = 0; k < n; k++, nv++, nb++)
                ground_vertex(buf + 6 * nb, poly[k][0], poly[k][1]);
        }
    }
    if (nb > 0) {
        glBindBuffer(GL_ARRAY_BUFFER, s->gq_vbo);
        glBufferSubData(GL_ARRAY_BUFFER, 4 * 6 * sizeof(float), (size_t)nb * 6 * sizeof(float),
                        buf);
    }
}

/* The sky at the far plane, drawn after the opaque scene so early depth
 * rejection skips the pixels already covered, and only over the part of the
 * image where a ray can miss the ground: a ray d (z down) hits the ground
 * square within D of the eye, at height h, when d_z / |d| > sin(delta),
 * tan(delta) = h / D.  So the sky polygon is the screen clipped to
 * d_z < sin(delta) |d|max + 0.01, a half-plane in NDC (d is linear in the
 * NDC position; |d| <= |d|max over the screen). */
static void draw_sky(rr_scene *s, const rr_view *v)
{
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glUseProgram(s->sky_prog);
    double fw[3], rt[3], up[3];
    rr_v3_sub(v->at, v->eye, fw);
    rr_v3_normalize(fw);
    rc_cross(fw, v->up, rt);
    if (rr_v3_norm(rt) < 1e-9) {
        const double alt[3] = {1, 0, 0};
        rc_cross(fw, alt, rt);
    }
    rr_v3_normalize(rt);
    rc_cross(rt, fw, up);
    double ty = tan(v->fovy / 2), tx = ty * v->w / (double)v->h;
    glUniform3f(s->sky_f, (float)fw[0], (float)fw[1], (float)fw[2]);
    glUniform3f(s->sky_r, (float)rt[0], (float)rt[1], (float)rt[2]);
    glUniform3f(s->sky_u, (float)up[0], (float)up[1], (float)up[2]);
    glUniform2f(s->sky_t, (float)tx, (float)-ty); /* image rows top-first */
    /* d(x, y) = fw + x tx rt - y ty up; g = d_z - k < 0 is the sky side */
    double D = fmin(fmin(v->eye[0] - s->gx[0], s->gx[1] - v->eye[0]),
                    fmin(v->eye[1] - s->gy[0], s->gy[1] - v->eye[1]));
    double hgt = -v->eye[2];
    double ax = tx * rt[2], ay = -ty * up[2], c0 = fw[2];
    double k = INFINITY; /* no clipping */
    if (D > 1 && hgt > 0)
        k = hgt / sqrt(hgt * hgt + D * D) * sqrt(1 + tx * tx + ty * ty) + 0.01;
    const double sq[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    float poly[12];
    int n = 0;
    for (int i = 0; i < 4; i++) {
        const double *a = sq[i], *b = sq[(i + 1) % 4];
        double ga = ax * a[0] + ay * a[1] + c0 - k, gb = ax * b[0] + ay * b[1] + c0 - k;
        if (ga < 0) {
            poly[2 * n] = (float)a[0];
            poly[2 * n + 1] = (float)a[1];
            n++;
        }
        if ((ga < 0) != (gb < 0)) {
            double u = ga / (ga - gb);
            poly[2 * n] = (float)(a[0] + u * (b[0] - a[0]));
            poly[2 * n + 1] = (float)(a[1] + u * (b[1] - a[1]));
            n++;
        }
    }
    if (n >= 3) {
        glUniform2fv(s->sky_poly, n, poly);
        glBindVertexArray(s->sky_vao);
        glDrawArrays(GL_TRIANGLE_FAN, 0, n);
    }
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
}

/* The vehicle's box projected into view v: its bounds in NDC; 0 when a
 * corner is behind the eye. */
static int vehicle_ndc(const rr_scene *s, const rr_view *v, double lo[2], double hi[2])
{
    rr_box3 b;
    vehicle_box(s, &b);
    lo[0] = lo[1] = INFINITY;
    hi[0] = hi[1] = -INFINITY;
    for (int k = 0; k < 8; k++) {
        double p[3], c[3];
        rr_box_corner(&b, k, p);
        double w = rr_mat4_apply(v->vp, p, c);
        if (!(w > 1e-6))
            return 0;
        for (int i = 0; i < 2; i++) {
            lo[i] = fmin(lo[i], c[i] / w);
            hi[i] = fmax(hi[i], c[i] / w);
        }
    }
    return 1;
}

/* The larger side, in pixels, of the vehicle's box on screen in view v
 * (the view's size when a corner is behind the eye). */
static double vehicle_pixels(const rr_scene *s, const rr_view *v)
{
    double lo[2], hi[2];
    if (!vehicle_ndc(s, v, lo, hi))
        return fmax(v->w, v->h);
    return fmax((hi[0] - lo[0]) * 0.5 * v->w, (hi[1] - lo[1]) * 0.5 * v->h);
}

void rr_scene_vehicle_rect(rr_scene *s, const rc_snap_frame *f, const rr_view *v, double r[4])
{
    set_pose(s, f);
    double lo[2], hi[2];
    if (!vehicle_ndc(s, v, lo, hi)) { /* behind the eye: the whole view */
        lo[0] = lo[1] = -1;
        hi[0] = hi[1] = 1;
    }
    r[0] = v->x + (lo[0] + 1) * 0.5 * v->w;
    r[1] = v->y + (lo[1] + 1) * 0.5 * v->h;
    r[2] = v->x + (hi[0] + 1) * 0.5 * v->w;
    r[3] = v->y + (hi[1] + 1) * 0.5 * v->h;
}

/* Binds a lit program and sets its per-view uniforms. */
static void view_uniforms(const rr_scene *s, const prog_lit *p, const rr_view *v)
{
    glUseProgram(p->id);
    glUniformMatrix4fv(p->vp, 1, GL_FALSE, v->vp.m);
    glUniformMatrix4fv(p->light, 1, GL_FALSE, s->light_tex.m);
    glUniform3f(p->ldir, (float)s->ldir[0], (float)s->ldir[1], (float)s->ldir[2]);
    glUniform3f(p->eye, (float)v->eye[0], (float)v->eye[1], (float)v->eye[2]);
    glUniform1f(p->fog, (float)rr_fog_start(v));
    glUniform1i(p->shadow, 0);
}

void rr_scene_draw_view(rr_scene *s, const rc_snap_frame *f, const rr_view *v)
{
    set_pose(s, f);
    glFrontFace(GL_CW); /* the projection flips y */
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE); /* thin or open shapes: two-sided */
    bind_view(s, s->fbo_ms, v);
    /* colour needs no clear: the sky, drawn at the far plane behind
     * everything, covers every pixel the scene leaves */
    glClear(GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, s->tex_shadow);
    prog_lit *p = &s->lit;
    int lod = vehicle_pixels(s, v) < LOD_PIXELS * (s->o.px_scale > 1 ? s->o.px_scale : 1);
    if (s->h->n_obstacles > 0) {
        /* the obstacles no shadow can reach this frame without the taps */
        view_uniforms(s, &s->obs_ns, v);
        draw_ctx cn = {s, 0, lod, &s->obs_ns};
        draw_obstacles(&cn, 0);
        view_uniforms(s, &s->obs, v);
        draw_ctx co = {s, 0, lod, &s->obs};
        draw_obstacles(&co, 1);
    }
    view_uniforms(s, p, v);
    draw_ctx c = {s, 0, lod, p};

    /* ground markers: launch point, touchdown point (once reached) */
    const rr_track *tr = s->tr;
    const double up_n[3] = {0, 0, -1};
    double Rg[9];
    rr_basis_from_z(up_n, Rg);
    {
        const double t0[3] = {tr->launch_xyz[0], tr->launch_xyz[1], -0.002};
        const double sc[3] = {0.035, 0.035, 1};
        draw(&c, &s->disc, Rg, t0, sc, C_LAUNCH, RR_M_LIT);
    }
    if (tr->has_touchdown && f->t_s >= tr->t_touchdown) {
        const double t1[3] = {tr->touchdown_xyz[0], tr->touchdown_xyz[1], -0.003};
        const double sc[3] = {0.06, 0.06, 1};
        draw(&c, &s->disc, Rg, t1, sc, C_TD, RR_M_LIT);
    }
    /* the CG path so far */
    if (s->have_path) {
        size_t k = s->path_kept[rr_track_count_at(tr, f->t_s)];
        if (k >= 2) {
            const float pc[4] = {C_PATH[0], C_PATH[1], C_PATH[2], 1};
            rr_mat4 I = rr_mat4_identity();
            const float nm[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
            glUniformMatrix4fv(p->model, 1, GL_FALSE, I.m);
            glUniformMatrix3fv(p->nmat, 1, GL_FALSE, nm);
            glUniform4fv(p->color, 1, pc);
            glUniform1i(p->mode, RR_M_PATH);
            /* the tube fades out toward the eye (it would fill the view): in
             * the chase cameras nearer than 0.45-0.75 of the distance to
             * what they look at (at most 0.8-1.4 m), elsewhere nearer than
             * 0.6-1.2 m */
            double da[3];
            rr_v3_sub(v->eye, v->at, da);
            double dat = rr_v3_norm(da);
            int chase =
                v->kind == RR_CAM_FOLLOW || v->kind == RR_CAM_ORBIT || v->kind == RR_CAM_CONTACT;
            glUniform2f(p->fade, (float)(chase ? fmin(0.45 * dat, 0.8) : 0.6),
                        (float)(chase ? fmin(0.75 * dat, 1.4) : 1.2));
            glBindVertexArray(s->path.vao);
            GLsizei cnt = (GLsizei)((k - 1) * 36);
            if (cnt > s->path.count)
                cnt = s->path.count;
            glDrawElements(GL_TRIANGLES, cnt, GL_UNSIGNED_INT, (void *)0);
        }
    }
    draw_vehicle(&c, f);
    /* the ground after the opaque objects: early depth rejection skips its
     * shader (grid, fog, shadow taps) wherever they cover it */
    draw_ground(s, v);
    draw_sky(s, v);
    glUseProgram(p->id);
    /* wind: an arrow beside the vehicle at 1 m altitude */
    double wn = rr_v3_norm(s->h->wind_mps);
    if (wn > 0.01) {
        double sm[3];
        rr_track_smooth_at(tr, f->t_s, sm);
        const double a[3] = {sm[0] - 0.6 * tr->dir[1] * -1.0, sm[1] - 0.6 * tr->dir[0], -1.0};
        double L = fmin(0.12 * wn, 0.8) / wn, w[3];
        for (int i = 0; i < 3; i++)
            w[i] = s->h->wind_mps[i] * L;
        draw_arrow(&c, a, w, 0.006, C_WIND);
    }
    /* contacts: always visible (drawn over the hull), coloured by state */
    if (f->n_contacts > 0) {
        build_contacts(s, f);
        glClear(GL_DEPTH_BUFFER_BIT);
        const float *cols[5] = {C_STICK, C_SLIP, C_SEP, C_NORMAL, C_FRICTION};
        rr_mat4 I = rr_mat4_identity();
        const float nm[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        glUniformMatrix4fv(p->model, 1, GL_FALSE, I.m);
        glUniformMatrix3fv(p->nmat, 1, GL_FALSE, nm);
        glUniform1i(p->mode, RR_M_LIT);
        for (int k = 0; k < 5; k++) {
            if (s->mk.batch[k].ni == 0 || s->mk.batch[k].oom)
                continue;
            glUniform4fv(p->color, 1, cols[k]);
            glBindVertexArray(s->cb_vao[k]);
            glDrawElements(GL_TRIANGLES, (GLsizei)s->mk.batch[k].ni, GL_UNSIGNED_INT, (void *)0);
        }
    }
    /* translucent rotor discs last */
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    draw_translucent_rotors(&c, f);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
}

uint8_t *rr_scene_finish(rr_scene *s, int *stride)
{
    int w = s->o.width, h = s->o.height;
    glDisable(GL_SCISSOR_TEST);
    if (s->samples > 0) { /* resolve */
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s->fbo_ms);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, s->fbo_res);
        glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s->fbo_res);
    } else { /* single-sampled: read it directly */
        glBindFramebuffer(GL_READ_FRAMEBUFFER, s->fbo_ms);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, w, h, GL_BGRA, GL_UNSIGNED_BYTE, s->raw ? s->raw : s->pixels);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (s->raw)
        rr_fxaa_apply(s->fxaa, s->raw, s->pixels, 4 * w);
    *stride = 4 * w;
    return s->pixels;
}
