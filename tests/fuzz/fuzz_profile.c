/* fuzz_profile.c - libFuzzer harness of the profile reader wrProfileLoad (contact/).
 *
 * wrProfileLoad reads a path, so each input is written to one temporary file (made once with
 * mkstemp in TMPDIR or /tmp, removed at exit) and read three times: as a wheel, as a rail and
 * with the kind from the file's header (the three ways a scenario's [profiles] reads one).
 * A profile it accepts is evaluated across its range and must give finite values inside it;
 * anything else must come back as a status with a message.  A crash, hang, leak or sanitizer
 * report is a finding.
 *
 * Run (README "Fuzzing"): build/tests/fuzz_profile -max_total_time=60 CORPUS_DIR
 * tests/data/fuzz/profile; tests/fuzz/replay.c replays tests/data/fuzz/profile in the normal
 * build. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "wr_profile.h"

int fuzzProfileOne(const uint8_t *data, size_t size);

static char gPath[512];

static void removeTemp(void) {
    if (gPath[0]) unlink(gPath);
}

int fuzzProfileOne(const uint8_t *data, size_t size) {
    if (!gPath[0]) {
        const char *dir = getenv("TMPDIR");
        snprintf(gPath, sizeof gPath, "%s/railode-fuzz-profile-XXXXXX",
                 dir && dir[0] ? dir : "/tmp");
        int fd = mkstemp(gPath);
        if (fd < 0) {
            perror("fuzz_profile: mkstemp");
            abort();
        }
        close(fd);
        atexit(removeTemp);
    }
    FILE *f = fopen(gPath, "wb");
    if (!f || fwrite(data, 1, size, f) != size || fclose(f) != 0) {
        perror("fuzz_profile: writing the input");
        abort();
    }
    const wrProfileKind kinds[3] = {WR_PROFILE_WHEEL, WR_PROFILE_RAIL, WR_PROFILE_KIND_FROM_FILE};
    for (int i = 0; i < 3; i++) {
        wrProfileFileDef def = wrDefaultProfileFileDef();
        def.kind = kinds[i];
        wrProfile *p = NULL;
        char err[WR_ERR_MAX] = "";
        wrStatus st = wrProfileLoad(gPath, &def, &p, err, sizeof err);
        if (st != WR_OK) {
            if (p || !err[0]) {
                fprintf(stderr, "fuzz_profile: a failed load left a profile or no message\n");
                abort();
            }
            continue;
        }
        double y0, y1;
        wrProfileGetRange(p, &y0, &y1);
        if (!(y0 < y1) || !isfinite(y0) || !isfinite(y1)) {
            fprintf(stderr, "fuzz_profile: a loaded profile's range [%g, %g] is empty\n", y0, y1);
            abort();
        }
        for (int k = 0; k <= 64; k++) {
            wrProfilePoint pt;
            wrProfileEval(p, y0 + (y1 - y0) * k / 64.0, &pt);
            if (!isfinite(pt.z) || !isfinite(pt.dz) || !isfinite(pt.d2z)) {
                fprintf(stderr, "fuzz_profile: a loaded profile is not finite at y = %g\n",
                        y0 + (y1 - y0) * k / 64.0);
                abort();
            }
        }
        wrProfileDestroy(p);
    }
    return 0;
}

#ifndef RAILODE_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return fuzzProfileOne(data, size); }
#endif
