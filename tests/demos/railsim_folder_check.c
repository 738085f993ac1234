/* railsim_folder_check.c - reads a railsim run folder back as a user's script would, and
 * checks it is complete and readable:
 *   railsim_folder_check DIR [FM_LO FM_HI]
 *   1. scenario.json parses (cJSON), says status "complete", names the program, versions
 *      and source revision, holds the resolved parameters (sections with keys) and one run
 *      per catenary model with its statistics; every number in it is finite;
 *   2. each timeseries*.csv: a header of names with units (every name ends in a unit
 *      suffix: _s, _m, _N, _rad, _1, _1pm), every row with as many fields as the header,
 *      each field a finite number or "nan"; the force columns of pantograph 0 finite on
 *      every row; the time column strictly increasing;
 *   3. statistics.csv: a header and one row per run;
 *   4. with FM_LO FM_HI: the flexible run's Fm of pantograph 0 lies in [FM_LO, FM_HI].
 * Prints what it read; exit 0 when every check passed, 1 otherwise. */
#include <cJSON.h>
#include <dirent.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int failures = 0;
static void failf(const char *what, const char *detail) {
    fprintf(stderr, "FAIL: %s%s%s\n", what, detail ? ": " : "", detail ? detail : "");
    failures++;
}

static char *slurp(const char *path, long *size) {
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *b = malloc((size_t)n + 1);
    if (b && fread(b, 1, (size_t)n, f) != (size_t)n) {
        free(b);
        b = NULL;
    }
    fclose(f);
    if (b) b[n] = 0;
    if (size) *size = n;
    return b;
}

/* every number of the tree finite (cJSON writes a non-finite number as null) */
static int allFinite(const cJSON *j) {
    if (cJSON_IsNull(j)) return 0;
    if (cJSON_IsNumber(j) && !isfinite(j->valuedouble)) return 0;
    for (const cJSON *c = j->child; c; c = c->next)
        if (!allFinite(c)) return 0;
    return 1;
}

static int hasUnit(const char *name) {
    static const char *units[] = {"_s", "_m", "_N", "_rad", "_1", "_1pm"};
    size_t n = strlen(name);
    for (size_t i = 0; i < sizeof units / sizeof *units; i++) {
        size_t u = strlen(units[i]);
        if (n > u && !strcmp(name + n - u, units[i])) return 1;
    }
    return 0;
}

static void checkCsv(const char *dir, const char *file, int forces) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    char *text = slurp(path, NULL);
    if (!text) {
        failf("cannot read", path);
        return;
    }
    char *save = NULL, *line = strtok_r(text, "\n", &save);
    int cols = 0, forceCol = -1, filtCol = -1;
    char header[65536];
    snprintf(header, sizeof header, "%s", line ? line : "");
    for (char *s2 = NULL, *tok = strtok_r(header, ",", &s2); tok; tok = strtok_r(NULL, ",", &s2)) {
        if (!hasUnit(tok)) failf("a column without a unit suffix", tok);
        if (!strcmp(tok, "p0_force_raw_N")) forceCol = cols;
        if (!strcmp(tok, "p0_force_filtered_N")) filtCol = cols;
        cols++;
    }
    if (forces && (forceCol < 0 || filtCol < 0)) failf("no p0 force columns in", file);
    int rows = 0, bad = 0;
    double tPrev = -INFINITY;
    for (line = strtok_r(NULL, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        int c = 0;
        char *p = line;
        for (;;) {
            char *end;
            double v = strtod(p, &end);
            int isNan = !strncmp(p, "nan", 3) && (p[3] == ',' || p[3] == 0);
            if (isNan)
                end = p + 3;
            else if (end == p || !isfinite(v))
                bad++;
            if (c == 0 && !(v > tPrev)) bad++;
            if (c == 0) tPrev = v;
            if ((c == forceCol || c == filtCol) && isNan) bad++;
            c++;
            if (*end == ',')
                p = end + 1;
            else {
                if (*end != 0) bad++;
                break;
            }
        }
        if (c != cols) bad++;
        rows++;
    }
    printf("  %s: %d columns, %d rows, %d bad fields\n", file, cols, rows, bad);
    if (rows < 2) failf("fewer than 2 rows in", file);
    if (bad) failf("bad fields in", file);
    free(text);
}

int main(int argc, char **argv) {
    if (argc != 2 && argc != 4) {
        fprintf(stderr, "usage: railsim_folder_check DIR [FM_LO FM_HI]\n");
        return 2;
    }
    const char *dir = argv[1];
    char path[4096];
    snprintf(path, sizeof path, "%s/scenario.json", dir);
    char *text = slurp(path, NULL);
    if (!text) {
        failf("cannot read", path);
        return 1;
    }
    cJSON *root = cJSON_Parse(text);
    free(text);
    if (!root) {
        failf("scenario.json does not parse", cJSON_GetErrorPtr());
        return 1;
    }
    const cJSON *status = cJSON_GetObjectItemCaseSensitive(root, "status");
    const cJSON *prog = cJSON_GetObjectItemCaseSensitive(root, "program");
    const cJSON *ver = cJSON_GetObjectItemCaseSensitive(root, "versions");
    const cJSON *par = cJSON_GetObjectItemCaseSensitive(root, "parameters");
    const cJSON *runs = cJSON_GetObjectItemCaseSensitive(root, "runs");
    if (!cJSON_IsString(prog) || strcmp(prog->valuestring, "railsim")) failf("program", NULL);
    if (!cJSON_IsString(status) || strcmp(status->valuestring, "complete"))
        failf("status is not complete", cJSON_IsString(status) ? status->valuestring : NULL);
    if (!cJSON_GetObjectItemCaseSensitive(ver, "railode") ||
        !cJSON_GetObjectItemCaseSensitive(ver, "source_revision"))
        failf("versions lack railode or source_revision", NULL);
    int sections = 0, keys = 0;
    for (const cJSON *s = par ? par->child : NULL; s; s = s->next, sections++)
        for (const cJSON *k = s->child; k; k = k->next)
            keys++;
    printf("  scenario.json: status %s, %d parameter sections, %d keys, %d runs\n",
           cJSON_IsString(status) ? status->valuestring : "?", sections, keys,
           cJSON_GetArraySize(runs));
    if (sections < 5 || keys < 50) failf("too few resolved parameters in scenario.json", NULL);
    if (!allFinite(root)) failf("a number of scenario.json is not finite (null)", NULL);
    int nruns = cJSON_GetArraySize(runs);
    if (nruns < 1) failf("no run in scenario.json", NULL);
    double fm = NAN;
    for (int i = 0; i < nruns; i++) {
        const cJSON *r = cJSON_GetArrayItem(runs, i);
        const cJSON *cat = cJSON_GetObjectItemCaseSensitive(r, "catenary");
        const cJSON *p0 = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(r, "pantographs"), 0);
        const cJSON *m = cJSON_GetObjectItemCaseSensitive(p0, "mean_N");
        const cJSON *sg = cJSON_GetObjectItemCaseSensitive(p0, "sigma_N");
        if (!cJSON_IsString(cat) || !cJSON_IsNumber(m) || !cJSON_IsNumber(sg)) {
            failf("a run without catenary, mean_N or sigma_N", NULL);
            continue;
        }
        printf("  run %d: %s catenary, Fm %.3f N, sigma %.3f N\n", i, cat->valuestring,
               m->valuedouble, sg->valuedouble);
        if (!strcmp(cat->valuestring, "flexible")) fm = m->valuedouble;
        char file[64];
        snprintf(file, sizeof file, "%s",
                 !strcmp(cat->valuestring, "flexible") ? "timeseries.csv"
                 : !strcmp(cat->valuestring, "rigid")  ? "timeseries_rigid.csv"
                                                       : "timeseries_lumped.csv");
        checkCsv(dir, file, 1);
    }
    checkCsv(dir, "settle.csv", 0);
    snprintf(path, sizeof path, "%s/statistics.csv", dir);
    text = slurp(path, NULL);
    int lines = 0;
    for (char *c = text; c && *c; c++)
        lines += *c == '\n';
    printf("  statistics.csv: %d lines\n", lines);
    if (lines != 1 + nruns)
        failf("statistics.csv does not hold a header and one row per run", NULL);
    free(text);
    if (argc == 4) {
        double lo = atof(argv[2]), hi = atof(argv[3]);
        printf("  Fm of the flexible run %.3f N, expected [%g, %g]\n", fm, lo, hi);
        if (!(fm >= lo && fm <= hi)) failf("Fm out of its range", NULL);
    }
    cJSON_Delete(root);
    printf("%s\n", failures ? "FAILED" : "ok");
    return failures ? 1 : 0;
}
