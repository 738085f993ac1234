/* fuzz_scenario.c - libFuzzer harness of the scenario reader (demos/scenario.c).
 *
 * Each input is a scenario file's text, read over the default scenario by
 * rsScenarioLoadBuffer (the parser rsScenarioLoad runs after reading the file).  A file it
 * accepts must survive the dump: rsScenarioDump of the result, read back over a fresh
 * default, gives the same values (rsScenarioEqual); a refused file must leave the scenario
 * untouched and give a message that starts with the file's name.  Either failure aborts (a
 * finding).  rsScenarioValidate is not called: it builds profiles and tracks from the paths
 * and sizes in the file (a fuzzer's /dev/zero or 1e6 m record), which is the libraries'
 * work, not the reader's.
 *
 * Run (README "Fuzzing"): build/tests/fuzz_scenario -max_total_time=60 CORPUS_DIR
 * tests/data/fuzz/scenario; tests/fuzz/replay.c replays tests/data/fuzz/scenario in the normal
 * build. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "scenario.h"

int fuzzScenarioOne(const uint8_t *data, size_t size);

int fuzzScenarioOne(const uint8_t *data, size_t size) {
    static rsScenario sc, before, back;
    char err[RS_ERR_MAX] = "";
    rsScenarioDefault(&sc);
    memcpy(&before, &sc, sizeof sc);
    if (!rsScenarioLoadBuffer(&sc, (const char *)data, size, "fuzz.ini", err, sizeof err)) {
        char diff[128];
        if (strncmp(err, "fuzz.ini", 8) != 0 || !rsScenarioEqual(&sc, &before, diff, sizeof diff)) {
            fprintf(stderr,
                    "fuzz_scenario: a refused file changed the scenario or its message "
                    "does not name the file: %s\n",
                    err);
            abort();
        }
        return 0;
    }
    /* the dump reads back to the same values (when it can be written: a text the file
     * format cannot hold makes rsScenarioDump return 0) */
    char *text = NULL;
    size_t len = 0;
    FILE *f = open_memstream(&text, &len);
    if (!f) return 0;
    int dumped = rsScenarioDump(&sc, f);
    fclose(f);
    if (dumped) {
        rsScenarioDefault(&back);
        char diff[256];
        if (!rsScenarioLoadBuffer(&back, text, len, "dump.ini", err, sizeof err)) {
            fprintf(stderr, "fuzz_scenario: the dump of an accepted file does not read back: %s\n",
                    err);
            abort();
        }
        if (!rsScenarioEqual(&sc, &back, diff, sizeof diff)) {
            fprintf(stderr, "fuzz_scenario: the dump reads back to another value in %s\n", diff);
            abort();
        }
    }
    free(text);
    return 0;
}

#ifndef RAILODE_FUZZ_REPLAY
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) { return fuzzScenarioOne(data, size); }
#endif
