/* rr_math.c - matrix helpers (see rr_math.h). */
#include "rr_math.h"

#include <math.h>
#include <string.h>

rr_mat4 rr_mat4_identity(void)
{
    rr_mat4 r;
    memset(&r, 0, sizeof r);
    r.m[0] = r.m[5] = r.m[10] = r.m[15] = 1.0f;
    return r;
}

rr_mat4 rr_mat4_mul(rr_mat4 a, rr_mat4 b)
{
    rr_mat4 r;
    for (int c = 0; c < 4; c++)
        for (int rw = 0; rw < 4; rw++) {
            double s = 0;
            for (int k = 0; k < 4; k++)
                s += (double)a.m[k * 4 + rw] * (double)b.m[c * 4 + k];
            r.m[c * 4 + rw] = (float)s;
        }
    return r;
}

rr_mat4 rr_mat4_perspective(double fovy, double aspect, double n, double f)
{
    rr_mat4 r;
    memset(&r, 0, sizeof r);
    double t = 1.0 / tan(fovy / 2);
    r.m[0] = (float)(t / aspect);
    r.m[5] = (float)t;
    r.m[10] = (float)((f + n) / (n - f));
    r.m[11] = -1.0f;
    r.m[14] = (float)(2 * f * n / (n - f));
    return r;
}

rr_mat4 rr_mat4_ortho(double l, double rt, double b, double t, double n, double f)
{
    rr_mat4 r = rr_mat4_identity();
    r.m[0] = (float)(2 / (rt - l));
    r.m[5] = (float)(2 / (t - b));
    r.m[10] = (float)(-2 / (f - n));
    r.m[12] = (float)(-(rt + l) / (rt - l));
    r.m[13] = (float)(-(t + b) / (t - b));
    r.m[14] = (float)(-(f + n) / (f - n));
    return r;
}

void rr_v3_sub(const double a[3], const double b[3], double o[3])
{
    for (int i = 0; i < 3; i++)
        o[i] = a[i] - b[i];
}
double rr_v3_norm(const double a[3])
{
    return sqrt(rc_dot(a, a));
}
void rr_v3_normalize(double a[3])
{
    double n = rr_v3_norm(a);
    if (n > 0)
        for (int i = 0; i < 3; i++)
            a[i] /= n;
}

rr_mat4 rr_mat4_lookat(const double eye[3], const double at[3], const double up[3])
{
    double f[3], s[3], u[3];
    rr_v3_sub(at, eye, f);
    rr_v3_normalize(f);
    rc_cross(f, up, s);
    if (rr_v3_norm(s) < 1e-9) { /* looking along up: pick another */
        const double alt[3] = {1, 0, 0};
        rc_cross(f, alt, s);
    }
    rr_v3_normalize(s);
    rc_cross(s, f, u);
    rr_mat4 r = rr_mat4_identity();
    r.m[0] = (float)s[0];
    r.m[4] = (float)s[1];
    r.m[8] = (float)s[2];
    r.m[1] = (float)u[0];
    r.m[5] = (float)u[1];
    r.m[9] = (float)u[2];
    r.m[2] = (float)-f[0];
    r.m[6] = (float)-f[1];
    r.m[10] = (float)-f[2];
    r.m[12] = (float)-rc_dot(s, eye);
    r.m[13] = (float)-rc_dot(u, eye);
    r.m[14] = (float)rc_dot(f, eye);
    return r;
}

rr_mat4 rr_mat4_model(const double R[9], const double t[3], const double s[3])
{
    rr_mat4 r = rr_mat4_identity();
    for (int row = 0; row < 3; row++)
        for (int col = 0; col < 3; col++) {
            double v = R ? R[row * 3 + col] : (row == col ? 1.0 : 0.0);
            if (s)
                v *= s[col];
            r.m[col * 4 + row] = (float)v;
        }
    if (t)
        for (int row = 0; row < 3; row++)
            r.m[12 + row] = (float)t[row];
    return r;
}

double rr_mat4_apply(rr_mat4 M, const double p[3], double out[3])
{
    double v[4];
    for (int row = 0; row < 4; row++)
        v[row] = (double)M.m[row] * p[0] + (double)M.m[4 + row] * p[1] +
                 (double)M.m[8 + row] * p[2] + (double)M.m[12 + row];
    for (int i = 0; i < 3; i++)
        out[i] = v[i];
    return v[3];
}

void rr_basis_from_z(const double dir[3], double R[9])
{
    double z[3] = {dir[0], dir[1], dir[2]};
    rr_v3_normalize(z);
    double a[3] = {1, 0, 0};
    if (fabs(z[0]) > 0.9) {
        a[0] = 0;
        a[1] = 1;
    }
    double x[3], y[3];
    rc_cross(a, z, x);
    rr_v3_normalize(x);
    rc_cross(z, x, y);
    for (int i = 0; i < 3; i++) {
        R[i * 3 + 0] = x[i];
        R[i * 3 + 1] = y[i];
        R[i * 3 + 2] = z[i];
    }
}

void rr_m3_mul(const double A[9], const double B[9], double C[9])
{
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            C[i * 3 + j] = A[i * 3] * B[j] + A[i * 3 + 1] * B[3 + j] + A[i * 3 + 2] * B[6 + j];
}

void rr_m3_rot_z(double a, double R[9])
{
    double cz = cos(a), sz = sin(a);
    const double m[9] = {cz, -sz, 0, sz, cz, 0, 0, 0, 1};
    memcpy(R, m, sizeof m);
}
