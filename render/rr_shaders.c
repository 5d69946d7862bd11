/* rr_shaders.c - the GLSL sources (see rr_shaders.h). */
#include "rr_shaders.h"

const char *const RR_VS_LIT =
    "#version 330 core\n"
    "layout(location=0) in vec3 a_pos;\n"
    "layout(location=1) in vec3 a_nrm;\n"
    "uniform mat4 u_model; uniform mat3 u_nmat; uniform mat4 u_vp; uniform mat4 u_light;\n"
    "out vec3 v_w; out vec3 v_n; out vec4 v_l;\n"
    "void main(){ vec4 w = u_model*vec4(a_pos,1.0); v_w = w.xyz; v_n = u_nmat*a_nrm;\n"
    "  v_l = u_light*(w + vec4(0.008*normalize(v_n), 0.0)); gl_Position = u_vp*w; }\n";

/* The lit shader; compiled with SHADOWS 1 or 0 (no shadow map), and MATTE 1
 * for the obstacles: no specular term (the obstacles are a quarter of the
 * image in the bench's scene, and llvmpipe pays the highlight's normalize
 * and pow on every pixel).  u_light is
 * the light's view-projection already mapped to texture space [0,1]^3 (an
 * orthographic light, so w = 1); outside the map the border (depth 1) makes
 * the tap lit. */
const char *const RR_FS_LIT =
    "in vec3 v_w; in vec3 v_n; in vec4 v_l;\n"
    "uniform vec4 u_color; uniform vec3 u_ldir; uniform vec3 u_eye; uniform int u_mode;\n"
    "uniform float u_fog;\n"
    "uniform sampler2DShadow u_shadow; uniform vec2 u_fade;\n"
    "out vec4 o;\n"
    "const vec3 HORIZON = vec3(0.80, 0.86, 0.93);\n"
    "float shadowf(){\n"
    "#if SHADOWS\n"
    "  return texture(u_shadow, vec3(v_l.xy, min(v_l.z, 1.0) - 0.0008));\n" /* GL_LINEAR compare: 2x2 PCF in one fetch */
    "#else\n"
    "  return 1.0;\n"
    "#endif\n"
    "}\n"
    "void main(){\n"
    "  if (u_mode == 1) { o = u_color; return; }\n"
    "  if (u_mode == 3) {\n" /* the path: gone nearer than u_fade.x, dithered out to u_fade.y */
    "    float d = length(u_eye - v_w);\n"
    "    float th = fract(52.9829189 * fract(dot(gl_FragCoord.xy, vec2(0.06711056, "
    "0.00583715))));\n"
    "    if ((d - u_fade.x) / (u_fade.y - u_fade.x) < th) discard;\n"
    "  }\n"
    "  vec3 V = normalize(u_eye - v_w);\n"
    "  vec3 n = normalize(v_n); if (dot(n, V) < 0.0) n = -n;\n"
    "  vec3 base = u_color.rgb; float spec_k = 0.25;\n"
    "  float sh = shadowf();\n"
    "  float diff = max(dot(n, u_ldir), 0.0);\n"
    "#if MATTE\n"
    "  float spec = 0.0;\n"
    "#else\n"
    "  vec3 H = normalize(V + u_ldir);\n"
    "  float spec = spec_k * pow(max(dot(n, H), 0.0), 40.0);\n"
    "#endif\n"
    "  float hemi = 0.5 - 0.5 * n.z;\n"
    "  vec3 amb = mix(vec3(0.30, 0.28, 0.25), vec3(0.42, 0.46, 0.54), hemi);\n"
    "  vec3 c = base * (amb + vec3(1.0, 0.97, 0.90) * (0.80 * diff * sh)) + vec3(spec * sh);\n"
    "  float fog = clamp((length(u_eye - v_w) - u_fog) * 0.01, 0.0, 1.0);\n"
    "  o = vec4(mix(c, HORIZON, fog), u_color.a);\n"
    "}\n";

/* The ground: constant normal (up), so the lighting is two uniforms; the
 * metre grid and 10 cm lines are procedural (anti-aliased with fwidth).
 * Written for llvmpipe, which runs both sides of a branch: one reciprocal
 * of the footprint, products for quotients, the 10 cm lines as a select. */
const char *const RR_VS_GROUND =
    "#version 330 core\n"
    "layout(location=0) in vec3 a_pos;\n"
    "uniform mat4 u_model; uniform mat4 u_vp;\n"
    "out vec2 v_g;\n"
    "void main(){ vec4 w = u_model*vec4(a_pos,1.0); v_g = w.xy; gl_Position = u_vp*w; }\n";
/* The ground is z = 0, so the fragment needs only its (x, y): one varying
 * of two components instead of seven (llvmpipe interpolates each one per
 * pixel); the fog distance and the shadow-map coordinate (an affine map of
 * the ground point lifted 8 mm, the normal offset of the lit shader) follow
 * from it. */
const char *const RR_FS_GROUND =
    "in vec2 v_g;\n"
    "uniform vec4 u_color; uniform vec3 u_eye; uniform vec3 u_amb; uniform float u_diff;\n"
    "uniform float u_fog;\n"
    "uniform mat4 u_light; uniform sampler2DShadow u_shadow; uniform float u_px;\n"
    "out vec4 o;\n"
    "void main(){\n"
    "  vec2 g = v_g; vec2 fw = max(fwidth(g) * u_px, vec2(1e-5)); float fm = max(fw.x, fw.y);\n"
    "  vec2 ifw = 1.0 / fw;\n"
    "  vec2 f1 = abs(fract(g + 0.5) - 0.5) * ifw;\n"
    "  float l1 = (1.0 - min(min(f1.x, f1.y) * (1.0 / 1.5), 1.0)) * clamp((0.12 - fm) * 12.5, 0.0, "
    "1.0);\n"
    "  vec2 f2 = abs(fract(g * 10.0 + 0.5) - 0.5) * (0.1 * ifw);\n"
    "  float l2 = fm < 0.06 ? (1.0 - min(min(f2.x, f2.y), 1.0)) * clamp(1.5 - 20.0 * fm, 0.0, 1.0) "
    ": 0.0;\n"
    "  vec3 base = mix(u_color.rgb * (1.0 - 0.12 * l2), vec3(0.96, 0.96, 0.92), l1 * 0.85);\n"
    "  float sh = 1.0;\n"
    "#if SHADOWS\n"
    /* one hardware 2x2-PCF tap, as on the objects: four (16 texels) cost
     * 2-4 ms of CPU a frame and served to blur the cage's sub-texel
     * shadow, which is no longer cast */
    "  vec3 p = (u_light * vec4(g, -0.008, 1.0)).xyz;\n"
    "  sh = texture(u_shadow, vec3(p.xy, min(p.z, 1.0) - 0.0008));\n"
    "#endif\n"
    "  vec3 c = base * (u_amb + vec3(1.0, 0.97, 0.90) * (u_diff * sh));\n"
    "  float fog = clamp((length(u_eye - vec3(g, 0.0)) - u_fog) * 0.01, 0.0, 1.0);\n"
    "  o = vec4(mix(c, vec3(0.80, 0.86, 0.93), fog), 1.0);\n"
    "}\n";

const char *const RR_VS_DEPTH = "#version 330 core\n"
                                "layout(location=0) in vec3 a_pos;\n"
                                "uniform mat4 u_model; uniform mat4 u_light;\n"
                                "void main(){ gl_Position = u_light*u_model*vec4(a_pos,1.0); }\n";
const char *const RR_FS_DEPTH = "#version 330 core\nvoid main(){}\n";

/* The sky as a polygon of up to 6 NDC vertices (a fan): the part of the
 * image where a ray can miss the ground (draw_sky). */
const char *const RR_VS_SKYPOLY = "#version 330 core\n"
                                  "uniform vec2 u_poly[6]; out vec2 v_ndc;\n"
                                  "void main(){ vec2 p = u_poly[gl_VertexID]; v_ndc = p; "
                                  "gl_Position = vec4(p, 0.999999, 1.0); }\n";
const char *const RR_FS_SKY =
    "#version 330 core\n"
    "in vec2 v_ndc; uniform vec3 u_f; uniform vec3 u_r; uniform vec3 u_u; uniform vec2 u_t;\n"
    "out vec4 o;\n"
    "void main(){ vec3 d = normalize(u_f + v_ndc.x*u_t.x*u_r + v_ndc.y*u_t.y*u_u);\n"
    "  float e = clamp(-d.z, 0.0, 1.0);\n"
    "  vec3 c = mix(vec3(0.80, 0.86, 0.93), vec3(0.30, 0.50, 0.82), sqrt(e));\n"
    "  o = vec4(c, 1.0); }\n";
