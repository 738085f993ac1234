/* data_profile.h - a profile file of tests/data loaded for a test (test_profile,
 * test_profile_combos): NULL after a failed check that prints the file's message. */
#ifndef WR_TEST_DATA_PROFILE_H
#define WR_TEST_DATA_PROFILE_H

#include <stdio.h>

#include "rtest.h"
#include "wr_profile.h"

static inline wrProfile *loadDataProfile(const char *name, const wrProfileFileDef *def) {
    char path[512], err[WR_ERR_MAX] = "";
    snprintf(path, sizeof path, "%s/%s", RAILODE_TEST_DATA, name);
    wrProfile *p = NULL;
    wrStatus st = wrProfileLoad(path, def, &p, err, sizeof err);
    if (st != WR_OK) fprintf(stderr, "load %s: %s %s\n", name, wrStatusName(st), err);
    RT_CHECK(st == WR_OK && p != NULL);
    return p;
}

#endif
