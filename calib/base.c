/* base.c - base-vehicle mass properties from Table 2 (docs/data.md A3/A4/A5).
 *
 * Composite = base + battery + IM, all about F (parallel-axis theorem), the
 * IM a point mass at the pivot S (WL 22.0 cm) plus its offset along I_B.
 * Two configurations (system 1: 19.8 g battery, 6 g IM at 4 cm; system 2:
 * 13.7 g battery, 10 g IM at 6 cm) give, per quantity, two equations:
 *   mass:  m_b = M - m_bat - m_IM (both give 64.6 g);
 *   WL:    m_b z_b + m_bat z_bat = M z_cg - m_IM z_IM   -> z_bat, z_b exactly;
 *   SL and Ixz: x_b, x_bat and the base Ixz by least squares on the relative
 *          errors of the two CG SL and the two Ixz (with the battery on the axis
 *          the Ixz alone misses one composite by 2 %);
 *   Ixx, Iyy, Izz about F:  J_b + m_bat k = J_F - battery and IM parallel-axis
 *          terms -> J_b and k (battery own inertia per gram) exactly; a
 *          negative k (not physical) is clamped to 0 and J_b then taken as the
 *          mean of the two equations (the misfit is well below 1 %);
 * rc_calib_compose() recomposes the way engine/mass.c does, for the 1 % check. */
#include <math.h>
#include <string.h>

#include "calib.h"
#include "fit.h"

const rc_calib_composite rc_calib_table2[2] = {
    /* mass, cg sl (mm as cm), cg wl, ixx, iyy, izz, ixz, battery g, IM g, IM offset cm */
    {90.4, 0.265, 20.6, 3447, 3714, 854, -32, 19.8, 6, 4},
    {88.3, 0.68, 20.4, 3368, 3867, 1075, -92, 13.7, 10, 6},
};

/* tensor elements about F of a body with inertia Icg (xx, yy, zz, xz) at CG (x, 0, z) */
static void to_F(double m, double x, double z, const double Icg[4], double J[4])
{
    J[0] = Icg[0] + m * z * z;
    J[1] = Icg[1] + m * (x * x + z * z);
    J[2] = Icg[2] + m * x * x;
    J[3] = Icg[3] - m * x * z;
}

void rc_calib_compose(const rc_calib_base *b, double bat_g, double im_g, double im_off,
                      double out[7])
{
    double Ib[4] = {b->ixx, b->iyy, b->izz, b->ixz}, J[4], Jt[4] = {0, 0, 0, 0};
    to_F(b->mass_g, b->cg_sl_cm, b->cg_wl_cm, Ib, J);
    for (int i = 0; i < 4; i++)
        Jt[i] += J[i];
    double Ibat[4] = {bat_g * b->kxx, bat_g * b->kyy, bat_g * b->kzz, 0};
    to_F(bat_g, b->battery_sl_cm, b->battery_wl_cm, Ibat, J);
    for (int i = 0; i < 4; i++)
        Jt[i] += J[i];
    double Iim[4] = {0, 0, 0, 0};
    to_F(im_g, im_off, RC_CALIB_PIVOT_WL_CM, Iim, J);
    for (int i = 0; i < 4; i++)
        Jt[i] += J[i];
    double M = b->mass_g + bat_g + im_g;
    double cx = (b->mass_g * b->cg_sl_cm + bat_g * b->battery_sl_cm + im_g * im_off) / M;
    double cz =
        (b->mass_g * b->cg_wl_cm + bat_g * b->battery_wl_cm + im_g * RC_CALIB_PIVOT_WL_CM) / M;
    out[0] = M;
    out[1] = cx;
    out[2] = cz;
    out[3] = Jt[0] - M * cz * cz;
    out[4] = Jt[1] - M * (cx * cx + cz * cz);
    out[5] = Jt[2] - M * cx * cx;
    out[6] = Jt[3] + M * cx * cz;
}

void rc_calib_base_from_table2(rc_calib_base *b)
{
    const rc_calib_composite *c = rc_calib_table2;
    memset(b, 0, sizeof *b);
    double mb[2], rz[2], rx[2];
    for (int i = 0; i < 2; i++) {
        mb[i] = c[i].mass_g - c[i].battery_g - c[i].im_g;
        rz[i] = c[i].mass_g * c[i].cg_wl_cm - c[i].im_g * RC_CALIB_PIVOT_WL_CM;
        rx[i] = c[i].mass_g * c[i].cg_sl_cm - c[i].im_g * c[i].im_offset_cm;
    }
    b->mass_g = 0.5 * (mb[0] + mb[1]);
    /* m_b z_b + m_bat,i z_bat = rz_i */
    b->battery_wl_cm = (rz[0] - rz[1]) / (c[0].battery_g - c[1].battery_g);
    b->cg_wl_cm = 0.5 *
                  ((rz[0] - c[0].battery_g * b->battery_wl_cm) +
                   (rz[1] - c[1].battery_g * b->battery_wl_cm)) /
                  b->mass_g;
    /* SL and Ixz together: unknowns u = m_b x_b, v = x_bat, J = base Ixz about F;
     *   M_i cx_i = u + m_bat,i v + m_IM,i x_IM,i                      (2 equations)
     *   Ixz_i = J + v m_bat,i (cz_i - z_bat) + u cz_i + m_IM,i x_IM,i (cz_i - z_IM)  (2)
     * least squares on the relative errors (the Ixz alone cannot meet both
     * composites within 1 % with the battery on the axis). */
    double A[4][3], y[4];
    for (int i = 0; i < 2; i++) {
        double w = 1 / (fabs(c[i].cg_sl_cm) * c[i].mass_g);
        A[i][0] = w;
        A[i][1] = w * c[i].battery_g;
        A[i][2] = 0;
        y[i] = w * rx[i];
        w = 1 / fabs(c[i].ixz);
        A[2 + i][0] = w * c[i].cg_wl_cm;
        A[2 + i][1] = w * c[i].battery_g * (c[i].cg_wl_cm - b->battery_wl_cm);
        A[2 + i][2] = w;
        y[2 + i] =
            w * (c[i].ixz - c[i].im_g * c[i].im_offset_cm * (c[i].cg_wl_cm - RC_CALIB_PIVOT_WL_CM));
    }
    double sol[3] = {NAN, NAN, NAN}; /* left NaN if singular: the two configurations differ */
    rc_lstsq(&A[0][0], y, 4, 3, sol);
    b->cg_sl_cm = sol[0] / b->mass_g;
    b->battery_sl_cm = sol[1];
    double JbF_xz = sol[2];

    /* residual J about F per configuration after removing battery (parallel
     * axis only) and IM: r_i = J_b,F + m_bat,i k */
    double r[2][4];
    for (int i = 0; i < 2; i++) {
        double Ic[4] = {c[i].ixx, c[i].iyy, c[i].izz, c[i].ixz}, J[4], Jx[4];
        to_F(c[i].mass_g, c[i].cg_sl_cm, c[i].cg_wl_cm, Ic, J);
        double zero[4] = {0, 0, 0, 0};
        to_F(c[i].battery_g, b->battery_sl_cm, b->battery_wl_cm, zero, Jx);
        for (int k = 0; k < 4; k++)
            J[k] -= Jx[k];
        to_F(c[i].im_g, c[i].im_offset_cm, RC_CALIB_PIVOT_WL_CM, zero, Jx);
        for (int k = 0; k < 4; k++)
            r[i][k] = J[k] - Jx[k];
    }
    double kk[3], JbF[4];
    for (int k = 0; k < 3; k++) {
        kk[k] = (r[0][k] - r[1][k]) / (c[0].battery_g - c[1].battery_g);
        if (kk[k] < 0) {
            kk[k] = 0;
            JbF[k] = 0.5 * (r[0][k] + r[1][k]);
        } else {
            JbF[k] = r[0][k] - c[0].battery_g * kk[k];
        }
    }
    JbF[3] = JbF_xz;
    b->kxx = kk[0];
    b->kyy = kk[1];
    b->kzz = kk[2];
    /* base about its own CG */
    double x = b->cg_sl_cm, z = b->cg_wl_cm, m = b->mass_g;
    b->ixx = JbF[0] - m * z * z;
    b->iyy = JbF[1] - m * (x * x + z * z);
    b->izz = JbF[2] - m * x * x;
    b->ixz = JbF[3] + m * x * z;
}
