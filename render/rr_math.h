/* rr_math.h - small column-major 4x4 float matrices for GL; double 3-vectors
 * and row-major 3x3 matrices; the cross, dot and matrix-vector products
 * are base/rc_vec.h's, shared with the engine. */
#ifndef RR_MATH_H
#define RR_MATH_H

#include "rc_vec.h" /* rc_cross, rc_dot, rc_mv (A*v): the engine's, one copy */

typedef struct {
    float m[16];
} rr_mat4; /* column-major, m[col*4+row] */

rr_mat4 rr_mat4_identity(void);
rr_mat4 rr_mat4_mul(rr_mat4 a, rr_mat4 b); /* a*b */
rr_mat4 rr_mat4_perspective(double fovy_rad, double aspect, double znear, double zfar);
rr_mat4 rr_mat4_ortho(double l, double r, double b, double t, double n, double f);
/* View matrix from eye, target and up (right-handed, camera looks along -z). */
rr_mat4 rr_mat4_lookat(const double eye[3], const double at[3], const double up[3]);
/* Model matrix: x -> R*(s.*x) + t, R row-major 3x3 (may be NULL = identity). */
rr_mat4 rr_mat4_model(const double R[9], const double t[3], const double s[3]);
/* Transform a point: out = M*(p,1), returns clip w. */
double rr_mat4_apply(rr_mat4 M, const double p[3], double out[3]);

void rr_v3_sub(const double a[3], const double b[3], double o[3]);
double rr_v3_norm(const double a[3]);
void rr_v3_normalize(double a[3]);
/* Row-major 3x3: C = A*B. */
void rr_m3_mul(const double A[9], const double B[9], double C[9]);
/* Rotation by angle a about z. */
void rr_m3_rot_z(double a, double R[9]);
/* Orthonormal basis (R row-major: columns e1, e2, dir) with third column = dir. */
void rr_basis_from_z(const double dir[3], double R[9]);

#endif
