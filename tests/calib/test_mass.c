/* test_mass.c - the base vehicle derived from Table 2 recomposes Table 2
 * within 1 %: in the calibration's own algebra and through the engine
 * (engine/mass.c) with the committed scenes/params/fitted.yaml and no
 * composite values in the scene. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <cmocka.h>

#include "calib.h"
#include "model.h"

static const char *qname[7] = {"mass", "cg_sl", "cg_wl", "ixx", "iyy", "izz", "ixz"};

static void check7(const double got[7], const rc_calib_composite *c, const char *what)
{
    const double want[7] = {c->mass_g, c->cg_sl_cm, c->cg_wl_cm, c->ixx, c->iyy, c->izz, c->ixz};
    for (int k = 0; k < 7; k++) {
        double rel = fabs(got[k] - want[k]) / fabs(want[k]);
        if (rel > 0.01)
            fprintf(stderr, "%s %s: %g vs Table 2 %g (%.2f %%)\n", what, qname[k], got[k], want[k],
                    100 * rel);
        assert_true(rel <= 0.01);
    }
}

static void algebra(void **st)
{
    (void)st;
    rc_calib_base b;
    rc_calib_base_from_table2(&b);
    assert_true(fabs(b.mass_g - 64.6) < 1e-9);
    assert_true(fabs(b.battery_wl_cm - 24.4) < 0.05);
    assert_true(fabs(b.cg_wl_cm - 19.30) < 0.01);
    assert_true(b.kxx >= 0 && b.kyy >= 0 && b.kzz >= 0);
    for (int i = 0; i < 2; i++) {
        const rc_calib_composite *c = &rc_calib_table2[i];
        double o[7];
        rc_calib_compose(&b, c->battery_g, c->im_g, c->im_offset_cm, o);
        check7(o, c, "algebra");
    }
}

/* the engine's composition from the committed parameter file */
static void engine(void **st)
{
    (void)st;
    static const char *cfg[2] = {"battery_mAh: 300\n  im_mass_g: 6\n  im_offset_cm: 4\n",
                                 "battery_mAh: 250\n  im_mass_g: 10\n  im_offset_cm: 6\n"};
    for (int i = 0; i < 2; i++) {
        char yaml[2048];
        snprintf(yaml, sizeof yaml,
                 "name: compose\ninclude: %s/scenes/params/fitted.yaml\nvehicle:\n  %s",
                 RC_SOURCE_DIR, cfg[i]);
        rc_error err = {0};
        rc_scene *s = rc_scene_load_string(yaml, "compose", &err);
        if (!s)
            fprintf(stderr, "%s\n", err.msg);
        assert_non_null(s);
        rc_model *m = calloc(1, sizeof *m);
        assert_non_null(m);
        assert_int_equal(rc_model_setup(m, &s->p, NULL, &err), 0);
        rc_mass ms;
        rc_mass_compose(m, s->p.im_mass_g * 1e-3, s->p.im_offset_cm * 0.01, 0, 0, &ms);
        double o[7] = {ms.m * 1e3,    ms.cg_F[0] * 100, ms.cg_F[2] * 100, ms.I[0] * 1e7,
                       ms.I[4] * 1e7, ms.I[8] * 1e7,    ms.I[2] * 1e7};
        check7(o, &rc_calib_table2[i], "engine");
        free(m);
        rc_scene_free(s);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(algebra), cmocka_unit_test(engine)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
