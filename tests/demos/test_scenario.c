/* test_scenario.c - the scenario files of railsim (demos/scenario.h): the default and every
 * preset validate, the dump reads back to the same values bit for bit, --set, a file with a
 * value of every type read to the values written in it, and one test per class of bad input
 * (unknown section, unknown key, repeated key, malformed number, out of range, bad enum name,
 * missing file, and the reader's own: continuation, syntax, line length), each checking that
 * the message names the file, the line and the key and that nothing of the file was applied;
 * the checks of rsScenarioValidate name section and key.  Files: tests/data/scenario/. */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "rtest.h"
#include "scenario.h"

#define DATA RAILODE_TEST_DATA "/scenario/"

static rsScenario gA, gB; /* large: static */

/* sc dumped to text (malloc'd, NUL-terminated), NULL when the dump fails. */
static char *dumpText(const rsScenario *sc, size_t *len) {
    char *text = NULL;
    size_t n = 0;
    FILE *f = open_memstream(&text, &n);
    if (!f) return NULL;
    int ok = rsScenarioDump(sc, f);
    fclose(f);
    if (!ok) {
        free(text);
        return NULL;
    }
    if (len) *len = n;
    return text;
}

static void test_default_validates(void) {
    char err[RS_ERR_MAX] = "";
    rsScenarioDefault(&gA);
    int ok = rsScenarioValidate(&gA, err, sizeof err);
    printf("  default: %s\n", ok ? "valid" : err);
    RT_CHECK(ok);
    /* the seed's choices of the brief, independent of the table */
    RT_NEAR(gA.run.speed * 3.6, 250.0, 1e-12);
    RT_CHECK(gA.run.length == 600.0 && gA.run.settleTime == 1.0 && gA.run.vehicle == 1);
    RT_CHECK(gA.vehicle.antiRollStiffness == 2.0e6 && gA.vehicle.primaryHalfSpacing == 1.25);
    RT_CHECK(gA.vehicle.carBodyMass == 37500.0); /* the seed's Table 1 */
    RT_CHECK(gA.catenary.spanCount == 10 && gA.pantographs == 1);
    RT_CHECK(gA.pantograph[0].base == RO_BASE_BODY);
    /* the head starts at the first support of the ten spans, after the 3 extra spans of
     * 60 m (x = 180 m), and the statistics take spans 5 and 6 of the ten */
    RT_CHECK(gA.catenary.extraSpans == RO_EN50318_EXTRA_SPANS);
    RT_NEAR(rsScenarioPantographStartX(&gA, 0), 180.0, 1e-12);
    RT_NEAR(gA.run.startX, 180.0 - 17.25 / 2, 1e-12);
    RT_CHECK(gA.stats.sectionStart == 420.0 && gA.stats.sectionEnd == 540.0);
    RT_CHECK(gA.irregularity.enabled == 1 && gA.irregularity.def.seed == 1);
    RT_CHECK(gA.wheel.file[0] == '\0' && gA.rail.file[0] == '\0');
}

static void test_presets_validate(void) {
    char err[RS_ERR_MAX];
    RT_CHECK(rsPresetCount() == 6);
    for (int i = 0; i < rsPresetCount(); i++) {
        err[0] = '\0';
        int ok = rsScenarioPreset(&gA, rsPresetName(i), err, sizeof err) &&
                 rsScenarioValidate(&gA, err, sizeof err);
        printf("  preset %-18s %s (%d pantograph(s), vehicle %d, %.0f km/h)\n", rsPresetName(i),
               ok ? "valid" : err, gA.pantographs, gA.run.vehicle, gA.run.speed * 3.6);
        RT_CHECK(ok);
        RT_CHECK(strcmp(gA.name, rsPresetName(i)) == 0);
    }
    /* what makes each preset itself */
    RT_CHECK(rsScenarioPreset(&gA, "en50318-300", err, sizeof err));
    RT_CHECK(gA.run.vehicle == 0 && gA.pantograph[0].base == RO_BASE_CARRIER);
    RT_NEAR(gA.run.speed * 3.6, 300.0, 1e-12);
    RT_NEAR(gA.run.startX, 180.0, 1e-12); /* 3 extra spans of 60 m */
    RT_CHECK(rsScenarioPreset(&gA, "benchmark2015-two", err, sizeof err));
    RT_CHECK(gA.pantographs == 2 && gA.pantograph[1].levelCount == 3);
    RT_CHECK(gA.catenary.spanLength == 55.0 && gA.catenary.contactWire.tension == 22000.0);
    RT_CHECK(gA.catenary.presag == 0.055 && gA.catenary.dropperX[8] == 4.5 + 8 * 5.75);
    RT_CHECK(rsScenarioPreset(&gA, "manchester", err, sizeof err));
    RT_CHECK(gA.vehicle.carBodyMass == 32000.0);
    RT_CHECK(!rsScenarioPreset(&gA, "seed2", err, sizeof err));
    printf("  unknown preset: %s\n", err);
    RT_CHECK(strstr(err, "seed2") && strstr(err, "benchmark2015-two"));
}

/* Every preset dumped and read back over the default (over another preset for the seed)
 * gives the same values bit for bit; the dump of the result is the same text. */
static void test_dump_round_trip(void) {
    char err[RS_ERR_MAX], diff[128];
    for (int i = 0; i < rsPresetCount(); i++) {
        RT_CHECK(rsScenarioPreset(&gA, rsPresetName(i), err, sizeof err));
        size_t len = 0, len2 = 0;
        char *text = dumpText(&gA, &len);
        RT_CHECK(text != NULL);
        if (!text) continue;
        if (i == 0)
            RT_CHECK(rsScenarioPreset(&gB, "benchmark2015-two", err, sizeof err));
        else
            rsScenarioDefault(&gB);
        int ok = rsScenarioLoadBuffer(&gB, text, len, "dump.ini", err, sizeof err);
        if (!ok) printf("  %s\n", err);
        RT_CHECK(ok);
        diff[0] = '\0';
        int same = rsScenarioEqual(&gA, &gB, diff, sizeof diff);
        char *text2 = dumpText(&gB, &len2);
        int keys = 0, lines = 0;
        for (const char *c = text; *c; c++)
            if (*c == '\n') {
                lines++;
                if (c[1] && c[1] != '#' && c[1] != '[' && c[1] != '\n' && c[1] != ' ') keys++;
            }
        printf("  %-18s %zu bytes, %d lines, %d keys: %s\n", rsPresetName(i), len, lines, keys,
               same ? "reads back identical" : diff);
        RT_CHECK(same);
        RT_CHECK(text2 && len2 == len && memcmp(text, text2, len) == 0);
        /* (not memcmp of the whole struct: the library Default functions return structs
         * whose padding is indeterminate, and the sanitizer build's differs; rsScenarioEqual
         * compares every value field's bytes) */
        free(text);
        free(text2);
    }
    /* a speed in km/h that has no exact km/h text goes out as speed [m/s] */
    rsScenarioDefault(&gA);
    gA.run.speed = nextafter(250.0 / 3.6, 100.0);
    char *text = dumpText(&gA, NULL);
    RT_CHECK(text && (strstr(text, "\nspeed = ") || strstr(text, "\nspeed_kmh = ")));
    rsScenarioDefault(&gB);
    RT_CHECK(text && rsScenarioLoadBuffer(&gB, text, strlen(text), "d.ini", err, sizeof err));
    RT_CHECK(gB.run.speed == gA.run.speed);
    free(text);
    /* a path with a ';' cannot be written (inih takes " ;" for a comment): the dump refuses */
    snprintf(gA.output.folder, sizeof gA.output.folder, "out ;x");
    RT_CHECK(dumpText(&gA, NULL) == NULL);
}

/* The dump holds every key of the table once, in its section, after a comment that starts
 * with the key's name and gives the seed's default; each dumped value, given back through
 * --set, leaves the scenario as it was (the set path reads what the dump writes). */
static void test_dump_lists_every_key(void) {
    char err[RS_ERR_MAX], diff[128];
    RT_CHECK(rsScenarioPreset(&gA, "benchmark2015-two", err, sizeof err));
    char *text = dumpText(&gA, NULL);
    RT_CHECK(text != NULL);
    if (!text) return;
    int keys = 0, aliases = 0;
    for (int i = 0; i < rsSectionCount(); i++) {
        char head[64];
        snprintf(head, sizeof head, "\n[%s]\n", rsSectionName(i));
        const char *sec = strstr(text, head);
        RT_CHECK(sec != NULL);
        if (!sec) continue;
        const char *next = strstr(sec + 1, "\n[");
        for (int k = 0; k < rsSectionKeyCount(i); k++) {
            const char *key = rsSectionKeyName(i, k);
            char pat[96], com[96];
            snprintf(pat, sizeof pat, "\n%s = ", key);
            snprintf(com, sizeof com, "\n# %s", key);
            const char *at = strstr(sec, pat);
            if (!at || (next && at > next)) {
                aliases++; /* speed is written as speed_kmh */
                RT_CHECK(strcmp(key, "speed") == 0);
                continue;
            }
            keys++;
            /* the comment right above: "# key ..." then "# seed default: ..." */
            const char *c = NULL;
            for (const char *h = sec; (h = strstr(h, com)) != NULL && h < at; h++)
                c = h;
            const char *d = c ? strstr(c, "\n# seed default: ") : NULL;
            RT_CHECK(c != NULL && d != NULL && d < at && !memchr(d + 1, '=', (size_t)(at - d - 1)));
            /* the value back through --set */
            const char *v = at + strlen(pat), *e = strchr(v, '\n');
            char value[1024], set[1200];
            size_t n = (size_t)(e - v);
            snprintf(value, sizeof value, "%.*s", (int)n, v);
            while (e[1] == ' ') { /* a list's continuation lines */
                const char *e2 = strchr(e + 1, '\n');
                size_t used = strlen(value);
                snprintf(value + used, sizeof value - used, " %.*s", (int)(e2 - e - 1), e + 1);
                e = e2;
            }
            snprintf(set, sizeof set, "%s.%s=%s", rsSectionName(i), key, value);
            memcpy(&gB, &gA, sizeof gA);
            int ok = rsScenarioSet(&gB, set, err, sizeof err);
            if (!ok) printf("  %s\n", err);
            RT_CHECK(ok && rsScenarioEqual(&gA, &gB, diff, sizeof diff));
        }
    }
    printf("  %d sections, %d keys in the dump (+%d alias), each set back to the same value\n",
           rsSectionCount(), keys, aliases);
    int rows = 0;
    for (int i = 0; i < rsSectionCount(); i++)
        rows += rsSectionKeyCount(i);
    RT_CHECK(keys + aliases == rows && aliases == 1);
    RT_CHECK(strstr(text, "Not settable") != NULL);
    free(text);
}

static void test_set(void) {
    char err[RS_ERR_MAX] = "";
    rsScenarioDefault(&gA);
    RT_CHECK(rsScenarioSet(&gA, "vehicle.car_body_mass=40000", err, sizeof err));
    RT_CHECK(gA.vehicle.carBodyMass == 40000.0);
    RT_CHECK(rsScenarioSet(&gA, " run.speed_kmh = 300 ", err, sizeof err));
    RT_CHECK(gA.run.speed == 300.0 / 3.6);
    RT_CHECK(rsScenarioSet(&gA, "pantograph2.contact_mode=ode_joint", err, sizeof err));
    RT_CHECK(gA.pantograph[1].contact.mode == RO_CONTACT_ODE_JOINT);
    RT_CHECK(rsScenarioSet(&gA, "suspension.primary_stiffness=1, 2, 3", err, sizeof err));
    RT_CHECK(gA.vehicle.primaryStiffness[2] == 3.0);
    RT_CHECK(rsScenarioSet(&gA, "droppers.positions=", err, sizeof err));
    RT_CHECK(gA.catenary.droppersPerSpan == 0);
    memcpy(&gB, &gA, sizeof gA);
    const char *bad[] = {"vehicle.car_body_mas=1", "vehicle.car_body_mass=-1",
                         "vehicles.car_body_mass=1", "car_body_mass=1", "run.catenary_model=soft"};
    const char *want[] = {"did you mean car_body_mass", "out of range", "unknown section",
                          "expected section.key=value", "expected one of flexible, rigid, lumped"};
    for (int i = 0; i < 5; i++) {
        err[0] = '\0';
        RT_CHECK(!rsScenarioSet(&gA, bad[i], err, sizeof err));
        printf("  %s\n", err);
        RT_CHECK(strstr(err, bad[i]) != NULL); /* names the assignment */
        RT_CHECK(strstr(err, want[i]) != NULL);
    }
    RT_CHECK(rsScenarioEqual(&gA, &gB, err, sizeof err));
}

/* A file with a value of every type: each field holds what the file says. */
static void test_good_file(void) {
    char err[RS_ERR_MAX] = "";
    rsScenarioDefault(&gA);
    int ok = rsScenarioLoad(&gA, DATA "good.ini", err, sizeof err);
    if (!ok) printf("  %s\n", err);
    RT_CHECK(ok);
    RT_CHECK(strcmp(gA.name, "good-file") == 0);
    RT_CHECK(gA.run.speed == 200.0 / 3.6 && gA.run.length == 500.0);
    RT_CHECK(gA.pantographs == 2 && gA.pantographSpacing == 10.0);
    RT_CHECK(gA.vehicle.carBodyInertia[0] == 6e4 && gA.vehicle.carBodyInertia[2] == 1.9e6);
    RT_CHECK(gA.vehicle.speedControl == RO_SPEED_FREE);
    RT_CHECK(gA.irregularity.def.seed == UINT64_MAX);
    RT_CHECK(gA.irregularity.def.channels[WR_IRR_GAUGE] == 0);
    RT_CHECK(gA.irregularity.def.channels[WR_IRR_LEVEL] == 1);
    const double dx[9] = {5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0};
    RT_CHECK(gA.catenary.droppersPerSpan == 9);
    for (int k = 0; k < 9; k++)
        RT_CHECK(gA.catenary.dropperX[k] == dx[k]);
    RT_CHECK(gA.pantograph[0].mass[0] == 7.5 && gA.pantograph[0].mass[1] == 14.0);
    RT_CHECK(gA.pantograph[0].mass[2] == 0.0 && isnan(gA.pantograph[0].headHeight));
    RT_CHECK(gA.pantograph[1].headHeight == 5.25);
    RT_CHECK(gA.pantograph[1].contact.mode == RO_CONTACT_BILATERAL);
    /* the relative profile path is taken from the file's folder, absolute */
    printf("  wheel_file -> %s\n", gA.wheel.file);
    RT_CHECK(gA.wheel.file[0] == '/' && strstr(gA.wheel.file, "MBench_S1002_v3.prw"));
    ok = rsScenarioValidate(&gA, err, sizeof err);
    printf("  good.ini: %s\n", ok ? "valid (the MBench S1002 file read as the wheel)" : err);
    RT_CHECK(ok);
}

/* A file that must be refused: the message starts with "FILE:LINE: " and holds the key and
 * the reason; the scenario is as it was. */
static void expectFileError(const char *file, int line, const char *key, const char *reason) {
    char path[1024], err[RS_ERR_MAX] = "", head[1100], diff[128];
    snprintf(path, sizeof path, DATA "%s", file);
    if (line > 0)
        snprintf(head, sizeof head, "%s:%d: ", path, line);
    else
        snprintf(head, sizeof head, "%s: ", path);
    rsScenarioDefault(&gA);
    memcpy(&gB, &gA, sizeof gA);
    int ok = rsScenarioLoad(&gA, path, err, sizeof err);
    printf("  %-22s %s\n", file, err);
    RT_CHECK(!ok);
    RT_CHECK(strncmp(err, head, strlen(head)) == 0);
    RT_CHECK(strstr(err, key) != NULL);
    RT_CHECK(strstr(err, reason) != NULL);
    RT_CHECK(rsScenarioEqual(&gA, &gB, diff, sizeof diff));
}

static void test_unknown_section(void) {
    expectFileError("unknown_section.ini", 4, "[vehical]", "unknown section");
}
static void test_unknown_key(void) {
    expectFileError("unknown_key.ini", 5, "[vehicle] car_mass", "unknown key");
}
static void test_repeated_key(void) {
    expectFileError("repeated_key.ini", 4, "[run] length", "given twice, first on line 2");
    expectFileError("repeated_alias.ini", 3, "[run] speed_kmh", "given as speed on line 2");
}
static void test_malformed_number(void) {
    expectFileError("malformed_number.ini", 3, "[vehicle] car_body_mass",
                    "'3.2e4x' is not a number");
    expectFileError("nan_number.ini", 2, "[vehicle] car_body_mass", "not a finite number");
    expectFileError("short_vector.ini", 2, "[vehicle] roof_point", "expected three");
}
static void test_out_of_range(void) {
    expectFileError("out_of_range.ini", 6, "[catenary] encumbrance",
                    "-1.2 is out of range, expected (0, 10] m");
}
static void test_bad_enum(void) {
    expectFileError("bad_enum.ini", 3, "[pantograph] contact_geometry",
                    "'round' is not a name it knows, expected one of strip, planar");
}
static void test_missing_file(void) {
    expectFileError("no_such_file.ini", 0, "no_such_file.ini", "cannot open");
    expectFileError("", 0, "scenario/", "cannot read"); /* a directory */
}
static void test_reader_errors(void) {
    expectFileError("continuation.ini", 3, "[run] length", "only a list continues");
    expectFileError("syntax.ini", 2, "'length 500'", "expected 'key = value'");
    expectFileError("no_section.ini", 1, "length", "before any [section]");
    expectFileError("long_line.ini", 2, "the line is 309 characters long", "at most 198");
    /* from memory: a NUL byte, CRLF line ends */
    char err[RS_ERR_MAX];
    rsScenarioDefault(&gA);
    RT_CHECK(!rsScenarioLoadBuffer(&gA,
                                   "[run]\nlength = 5\0"
                                   "00\n",
                                   18, "mem.ini", err, sizeof err));
    printf("  %s\n", err);
    RT_CHECK(strncmp(err, "mem.ini:2: ", 11) == 0 && strstr(err, "NUL"));
    RT_CHECK(
        rsScenarioLoadBuffer(&gA, "[run]\r\nlength = 450\r\n", 21, "crlf.ini", err, sizeof err));
    RT_CHECK(gA.run.length == 450.0);
    /* an indented section line after a key is a continuation for inih: refused, named */
    const char *t = "[run]\nlength = 400\n  [vehicle]\ncar_body_mass = 1\n";
    RT_CHECK(!rsScenarioLoadBuffer(&gA, t, strlen(t), "ind.ini", err, sizeof err));
    printf("  %s\n", err);
    RT_CHECK(strncmp(err, "ind.ini:3: [run] length: an indented section line", 49) == 0);
    /* an indented key right after a section line is a key (inih), given twice here */
    t = "[run]\nlength = 400\n[run]\n  length = 300\n";
    RT_CHECK(!rsScenarioLoadBuffer(&gA, t, strlen(t), "ind.ini", err, sizeof err));
    printf("  %s\n", err);
    RT_CHECK(strncmp(err, "ind.ini:4: [run] length: given twice, first on line 2", 53) == 0);
    /* a list without a count continued after a zero: the values keep their places */
    t = "[pantograph]\nlevel_count = 3\nstiffness = 7000, 0,\n    80\n";
    RT_CHECK(rsScenarioLoadBuffer(&gA, t, strlen(t), "list.ini", err, sizeof err));
    RT_CHECK(gA.pantograph[0].stiffness[0] == 7000.0 && gA.pantograph[0].stiffness[1] == 0.0 &&
             gA.pantograph[0].stiffness[2] == 80.0 && gA.pantograph[0].stiffness[3] == 0.0);
    RT_CHECK(gA.run.length == 450.0);
}

/* rsScenarioValidate: a library's message comes back with the section and key it concerns;
 * the run's own cross-checks name theirs. */
static void expectInvalid(const char *set, const char *head, const char *reason) {
    char err[RS_ERR_MAX] = "", one[128];
    rsScenarioDefault(&gA);
    for (const char *p = set, *e; p; p = e ? e + 1 : NULL) { /* assignments separated by '|' */
        e = strchr(p, '|');
        snprintf(one, sizeof one, "%.*s", e ? (int)(e - p) : (int)strlen(p), p);
        RT_CHECK(rsScenarioSet(&gA, one, err, sizeof err));
    }
    int ok = rsScenarioValidate(&gA, err, sizeof err);
    printf("  %-36s %s\n", set, err);
    RT_CHECK(!ok);
    RT_CHECK(strncmp(err, head, strlen(head)) == 0);
    RT_CHECK(strstr(err, reason) != NULL);
}

static void test_validate_names_keys(void) {
    expectInvalid("contact_wire.ea=30000", "[contact_wire] ea: ", "ancfCatenaryDef.contactWire.EA");
    expectInvalid("vehicle.wheelbase=9", "[vehicle] bogie_spacing: ", "carBodyLength = 26");
    expectInvalid("wheelset.flange_back_spacing=1.5",
                  "[wheelset] flange_back_spacing: ", "wrGeometryDef");
    expectInvalid("run.length=900", "[run] length", "outside the catenary");
    expectInvalid("irregularity.length=300", "[run] length", "irregularity's record");
    expectInvalid("run.speed_kmh=600", "[run] speed_kmh: ", "roVehicleDef.speed");
    expectInvalid("statistics.cutoff=600", "[statistics] cutoff", "out of range");
    expectInvalid("droppers.positions=30, 20", "[droppers] positions: ", "dropperX[1]");
    expectInvalid("run.pantographs=2|run.pantograph_spacing=30", "[run] pantograph_spacing",
                  "outside its length");
    expectInvalid("run.pantographs=2|run.start_x=0", "[run] length",
                  "pantograph 2 would run from x = -8.625 m");
    /* a struct filled in code is checked key by key too */
    rsScenarioDefault(&gA);
    gA.pantographs = 3;
    char err[RS_ERR_MAX] = "";
    RT_CHECK(!rsScenarioValidate(&gA, err, sizeof err));
    printf("  pantographs = 3 in code: %s\n", err);
    RT_CHECK(strncmp(err, "[run] pantographs = 3 is out of range, expected [1, 2]", 54) == 0);
}

int main(int argc, char **argv) {
    RT_RUN(test_default_validates);
    RT_RUN(test_presets_validate);
    RT_RUN(test_dump_round_trip);
    RT_RUN(test_dump_lists_every_key);
    RT_RUN(test_set);
    RT_RUN(test_good_file);
    RT_RUN(test_unknown_section);
    RT_RUN(test_unknown_key);
    RT_RUN(test_repeated_key);
    RT_RUN(test_malformed_number);
    RT_RUN(test_out_of_range);
    RT_RUN(test_bad_enum);
    RT_RUN(test_missing_file);
    RT_RUN(test_reader_errors);
    RT_RUN(test_validate_names_keys);
    return rtFinish();
}
