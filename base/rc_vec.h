/* rc_vec.h - the one copy of the small double 3-vector and row-major 3x3
 * helpers, shared by the engine and the renderer (library rc_base, header
 * only: static inline, no dependencies). The expressions and their order are
 * the engine's, so its results are the same to the last bit. */
#ifndef RC_VEC_H
#define RC_VEC_H

/* o = a x b (o may alias a or b) */
static inline void rc_cross(const double a[3], const double b[3], double o[3])
{
    double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
           z = a[0] * b[1] - a[1] * b[0];
    o[0] = x;
    o[1] = y;
    o[2] = z;
}
static inline double rc_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
/* o = M v, M row-major (o may not alias v) */
static inline void rc_mv(const double M[9], const double v[3], double o[3])
{
    o[0] = M[0] * v[0] + M[1] * v[1] + M[2] * v[2];
    o[1] = M[3] * v[0] + M[4] * v[1] + M[5] * v[2];
    o[2] = M[6] * v[0] + M[7] * v[1] + M[8] * v[2];
}
/* o = M^T v (o may not alias v) */
static inline void rc_mtv(const double M[9], const double v[3], double o[3])
{
    o[0] = M[0] * v[0] + M[3] * v[1] + M[6] * v[2];
    o[1] = M[1] * v[0] + M[4] * v[1] + M[7] * v[2];
    o[2] = M[2] * v[0] + M[5] * v[1] + M[8] * v[2];
}

#endif
