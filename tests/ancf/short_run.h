/* short_run.h - the short catenary of the ancf dynamics tests (test_determinism,
 * test_fast_scheme): 3 spans of the EN 50318 reference, form-found, on which a 120 N upward
 * load moves at 250 km/h from x = 50 m. */
#ifndef ANCF_TEST_SHORT_RUN_H
#define ANCF_TEST_SHORT_RUN_H

#include <stdio.h>

#include "ancf_catenary.h"
#include "rtest.h"

#define SHORT_RUN_X0 50.0             /* where the load starts [m] */
#define SHORT_RUN_SPEED (250.0 / 3.6) /* [m/s] */

/* The form-found 3-span catenary, or NULL after a failed check and its message. */
static inline ancfCatenary *shortRunCatenary(void) {
    char err[ANCF_ERR_MAX] = "";
    ancfCatenaryDef def = ancfDefaultCatenaryDef();
    def.spanCount = 3;
    ancfCatenary *cat = NULL;
    ancfStatus s = ancfCatenaryCreate(&def, &cat, err, sizeof err);
    RT_CHECK(s == ANCF_OK);
    if (s != ANCF_OK) printf("  %s\n", err);
    return cat;
}

#endif
