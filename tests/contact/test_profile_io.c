/* test_profile_io.c - the profile readers: SIMPACK header transformations, plain files,
 * vertical-side collapsing, and one test per kind of bad file (missing, empty, not
 * monotonic, NaN, unknown units, malformed line, implausible size (a wrong unit), a
 * truncated SIMPACK file, binary data, a directory), each error naming file and line; a
 * rail file already canted (found by its shape, turned back by railCant).
 * Fixtures: tests/data/bad/ (hand-written, see SOURCES-wrgeom.md) and files written here
 * into a temporary folder. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "rtest.h"
#include "wr_common.h"
#include "wr_profile.h"

static char gTmp[256];

static wrStatus load(const char *path, wrProfileKind kind, wrProfile **p, char *err,
                     size_t errSize) {
    wrProfileFileDef d = wrDefaultProfileFileDef();
    d.kind = kind;
    *p = NULL;
    err[0] = '\0';
    return wrProfileLoad(path, &d, p, err, errSize);
}

static const char *bad(const char *name) {
    static char path[512];
    snprintf(path, sizeof path, "%s/bad/%s", RAILODE_TEST_DATA, name);
    return path;
}

/* A rail z = y^2/600 mm (R300 crown, z in mm) written the way a foreign SIMPACK file
 * would hold it: in cm (units.len.f = 100), shifted (shift.y = 0.5 cm, shift.z = 0.1 cm),
 * turned (rotate = 0.01 rad), mirrored in y, and in reverse order (inversion = 1).
 * Reading must undo all of it: z(y) = y^2/600 mm to 1e-9 m in the middle of the range
 * (the spline through exact parabola points; the natural end conditions err only near
 * the ends). */
static void test_simpack_transformations(void) {
    char path[300];
    snprintf(path, sizeof path, "%s/transformed.prr", gTmp);
    FILE *f = fopen(path, "w");
    RT_CHECK(f != NULL);
    if (!f) return;
    const double a = 0.01, sy = 0.5, sz = 0.1;
    fprintf(f,
            "! written by test_profile_io.c\nheader.begin\n  version = 1\n  type = 0 ! "
            "rail\nheader.end\n"
            "spline.begin\n  approx.smooth = 0\n  type = 1 ! data file type, not wheel/rail\n"
            "  shift.y = %g\n  shift.z = %g\n  rotate = %g\n  mirror.y = 1\n  mirror.z = 0\n"
            "  inversion = 1\n  units.len.f = 100.\n  units.ang.f = 1.\n  point.begin\n",
            sy, sz, a);
    for (int i = 40; i >= -40; i--) {
        double y = 0.5 * i, z = y * y / 600.0;      /* final, mm */
        double ym = -y / 10.0, zm = z / 10.0;       /* undo the mirror, in cm */
        double yf = ym * cos(a) + zm * sin(a) - sy; /* undo the rotation, then the shift */
        double zf = -ym * sin(a) + zm * cos(a) - sz;
        fprintf(f, "    %.15g %.15g 1.0\n", yf, zf);
    }
    fprintf(f, "  point.end\nspline.end\n");
    fclose(f);
    wrProfile *p;
    char err[WR_ERR_MAX];
    wrStatus st = load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err);
    if (st != WR_OK) fprintf(stderr, "%s\n", err);
    RT_CHECK(st == WR_OK);
    if (!p) return;
    RT_CHECK(wrProfileGetKind(p) == WR_PROFILE_RAIL); /* the header's type, not spline.type */
    RT_CHECK(strcmp(wrProfileGetName(p), "transformed.prr") == 0);
    double y0, y1;
    wrProfileGetRange(p, &y0, &y1);
    RT_NEAR(y0, -0.020, 1e-12);
    RT_NEAR(y1, 0.020, 1e-12);
    for (double y = -0.012; y <= 0.012; y += 0.0007)
        RT_NEAR(wrProfileZ(p, y), y * y / 0.6, 1e-9);
    wrProfileDestroy(p);
    remove(path);
}

/* A plain two-column file: mm by default, or as its "# units:" line says; the kind must be
 * given (WR_EINVAL otherwise); mirrorY flips a file whose field side is at -y. */
static void test_plain_files(void) {
    char path[300];
    snprintf(path, sizeof path, "%s/plain.txt", gTmp);
    FILE *f = fopen(path, "w");
    RT_CHECK(f != NULL);
    if (!f) return;
    fprintf(f, "# wheel, field side at -y\n# units: cm\n\n");
    for (int i = -10; i <= 10; i++)
        fprintf(f, "%g\t%g\n", 0.1 * i, 0.01 * i); /* z = 0.1 y (file) */
    fclose(f);
    wrProfile *p;
    char err[WR_ERR_MAX];
    RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_EINVAL && !p);
    RT_CHECK(strstr(err, "kind") != NULL);
    wrProfileFileDef d = wrDefaultProfileFileDef();
    d.kind = WR_PROFILE_WHEEL;
    d.mirrorY = 1;
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_OK && p);
    if (!p) return;
    double y0, y1;
    wrProfileGetRange(p, &y0, &y1);
    RT_NEAR(y0, -0.010, 1e-12); /* 1 cm */
    RT_NEAR(y1, 0.010, 1e-12);
    RT_NEAR(wrProfileZ(p, 0.005), -0.1 * 0.005, 1e-12); /* mirrored: z = -0.1 y */
    wrProfileDestroy(p);
    d.lengthScale = 0;
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_EINVAL && !p);
    RT_CHECK(strstr(err, "lengthScale") != NULL);
    remove(path);
}

/* uic60_true.prr has vertical sides (runs of equal y): they collapse to the point a wheel
 * sees, the smallest depth, so the range ends at |y| = 40.435889 mm with z = 15.529605 mm
 * (the file's values). */
static void test_vertical_sides(void) {
    char path[512], err[WR_ERR_MAX];
    snprintf(path, sizeof path, "%s/uic60_true.prr", RAILODE_TEST_DATA);
    wrProfile *p;
    RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_OK && p);
    if (!p) return;
    double y0, y1;
    wrProfileGetRange(p, &y0, &y1);
    RT_NEAR(y0, -0.040435889, 1e-12);
    RT_NEAR(y1, 0.040435889, 1e-12);
    RT_NEAR(wrProfileZ(p, y0), 0.015529605, 1e-12);
    wrProfileDestroy(p);
}

/* A wheel file read as a rail is refused (the header's type contradicts the request). */
static void test_kind_mismatch(void) {
    char path[512], err[WR_ERR_MAX];
    snprintf(path, sizeof path, "%s/MBench_S1002_v3.prw", RAILODE_TEST_DATA);
    wrProfile *p;
    RT_CHECK(load(path, WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EFORMAT && !p);
    RT_CHECK(strstr(err, "type = 1") != NULL);
}

static void test_missing_file(void) {
    wrProfile *p;
    char err[WR_ERR_MAX];
    RT_CHECK(load(bad("no_such_profile.prr"), WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EIO &&
             !p);
    RT_CHECK(strstr(err, "no_such_profile.prr") != NULL);
}

static void test_empty_file(void) {
    wrProfile *p;
    char err[WR_ERR_MAX];
    RT_CHECK(load(bad("profile_empty.prw"), WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) ==
                 WR_EFORMAT &&
             !p);
    RT_CHECK(strstr(err, "profile_empty.prw") != NULL && strstr(err, "no profile points") != NULL);
}

/* Copies the first `lines` lines of src into dst (all when lines < 0), replacing every
 * line that starts (after blanks) with `key` by `replacement` (NULL: no replacement). */
static int copyFile(const char *src, const char *dst, int lines, const char *key,
                    const char *replacement) {
    FILE *in = fopen(src, "r"), *out = fopen(dst, "w");
    if (!in || !out) {
        if (in) fclose(in);
        if (out) fclose(out);
        return 0;
    }
    char buf[1100];
    for (int n = 0; (lines < 0 || n < lines) && fgets(buf, sizeof buf, in); n++) {
        const char *t = buf;
        while (*t == ' ' || *t == '\t')
            t++;
        if (key && strncmp(t, key, strlen(key)) == 0)
            fprintf(out, "%s\n", replacement);
        else
            fputs(buf, out);
    }
    fclose(in);
    fclose(out);
    return 1;
}

/* Writes text into gTmp/name; the path goes to path. */
static int writeFile(const char *name, const char *text, char *path, size_t pathSize) {
    snprintf(path, pathSize, "%s/%s", gTmp, name);
    FILE *f = fopen(path, "w");
    if (!f) return 0;
    fputs(text, f);
    fclose(f);
    return 1;
}

/* A file without a single byte (zero bytes, /dev/null) is "empty file", not "no profile
 * points" at line 0. */
static void test_zero_bytes(void) {
    wrProfile *p;
    char err[WR_ERR_MAX], path[300];
    RT_CHECK(load("/dev/null", WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EFORMAT && !p);
    RT_CHECK(strstr(err, "/dev/null: empty file, expected a SIMPACK profile or lines 'y z'"));
    RT_CHECK(writeFile("zero.prr", "", path, sizeof path));
    RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_EFORMAT && !p);
    RT_CHECK(strstr(err, path) == err && strstr(err, "zero.prr: empty file, expected") != NULL);
    printf("  zero bytes: %s\n", err + strlen(gTmp) + 1);
    remove(path);
}

/* Points that collapse under minSpacing (1e-5 m by default) are the file's content:
 * WR_EFORMAT naming the file (not WR_EINVAL, not the internal call).  Here the points at
 * 0.001, 0.002, 0.003 mm fall within 0.01 mm of the first, leaving 2 of 5. */
static void test_points_collapse(void) {
    wrProfile *p;
    char err[WR_ERR_MAX], path[300];
    RT_CHECK(writeFile("few.txt", "0 0\n0.001 0\n0.002 0\n0.003 0\n20 1\n", path, sizeof path));
    RT_CHECK(load(path, WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EFORMAT && !p);
    RT_CHECK(strstr(err, path) == err && strstr(err, "few.txt: only 2 points left") != NULL &&
             strstr(err, "minSpacing = 1e-05 m") != NULL);
    printf("  %s\n", err + strlen(gTmp) + 1);
    remove(path);
}

/* The copy gTmp/dst of tests/data/src with its `key` line replaced (copyFile) is WR_EFORMAT
 * with fragment in the message (printed without the random folder). */
static void expectEditedCopyError(const char *src, const char *dst, const char *key,
                                  const char *replacement, const char *fragment) {
    wrProfile *p;
    char err[WR_ERR_MAX], path[300], from[512];
    snprintf(from, sizeof from, "%s/%s", RAILODE_TEST_DATA, src);
    snprintf(path, sizeof path, "%s/%s", gTmp, dst);
    RT_CHECK(copyFile(from, path, -1, key, replacement));
    RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_EFORMAT && !p);
    RT_CHECK(strstr(err, fragment) != NULL);
    printf("  %s\n", err + strlen(gTmp) + 1);
    remove(path);
}

/* A SIMPACK point.dist.min beyond the spline's minSpacing range [0, 1e-3] m is WR_EFORMAT
 * naming its line (it was WR_EINVAL naming the def's field). */
static void test_dist_min_range(void) {
    expectEditedCopyError("MBench_UIC60_v3.prr", "distmin.prr", "point.dist.min",
                          "    point.dist.min = 2",
                          "distmin.prr:24: point.dist.min = 0.002 m is out of range");
}

/* A point that the header's transformations carry beyond the doubles (units.len.f = 1e-307:
 * 1e307 m per file unit, so y = -40.4 overflows) is WR_EFORMAT naming its line (11, the
 * first point), not a NaN profile. */
static void test_transformed_overflow(void) {
    expectEditedCopyError("uic60_true.prr", "overflow.prr", "units.len.f", "  units.len.f = 1e-307",
                          "overflow.prr:11: the point is not finite after the header's");
}

/* The def's spline def is checked before the file is opened: WR_EINVAL naming
 * wrProfileFileDef.spline, even for a file that does not exist. */
static void test_bad_spline_def(void) {
    wrProfile *p = NULL;
    char err[WR_ERR_MAX];
    wrProfileFileDef d = wrDefaultProfileFileDef();
    d.kind = WR_PROFILE_RAIL;
    d.spline.minSpacing = 0.01;
    RT_CHECK(wrProfileLoad(bad("no_such_profile.prr"), &d, &p, err, sizeof err) == WR_EINVAL && !p);
    RT_CHECK(strstr(err, "wrProfileFileDef.spline.minSpacing = 0.01 is out of range") != NULL);
    d.spline.cookie = 0;
    RT_CHECK(wrProfileLoad(bad("no_such_profile.prr"), &d, &p, err, sizeof err) == WR_EINVAL && !p);
    RT_CHECK(strstr(err, "wrProfileFileDef.spline was not made by wrDefaultProfileSplineDef()"));
}

/* The units line of a plain file: every unit of the list, "units:" or "units =" (one parser
 * with the irregularity reader); a 2 cm wide wheel written in each unit reads back 0.02 m
 * wide. */
static void test_plain_units(void) {
    static const struct {
        const char *line;
        double perMetre;
    } unit[] = {{"# units: mm", 1000.0},
                {"# units = cm", 100.0},
                {"! units: dm", 10.0},
                {"#units=m", 1.0},
                {"# units: in", 1.0 / 0.0254}};
    for (size_t k = 0; k < sizeof unit / sizeof unit[0]; k++) {
        char text[400], path[300], err[WR_ERR_MAX];
        int n = snprintf(text, sizeof text, "%s\n", unit[k].line);
        for (int i = -2; i <= 2; i++)
            n += snprintf(text + n, sizeof text - (size_t)n, "%.17g 0\n",
                          0.005 * i * unit[k].perMetre);
        RT_CHECK(writeFile("units.txt", text, path, sizeof path));
        wrProfile *p = NULL;
        RT_CHECK(load(path, WR_PROFILE_WHEEL, &p, err, sizeof err) == WR_OK && p);
        if (!p) {
            fprintf(stderr, "  '%s': %s\n", unit[k].line, err);
            continue;
        }
        double y0, y1;
        wrProfileGetRange(p, &y0, &y1);
        RT_NEAR(y1 - y0, 0.02, 1e-15);
        wrProfileDestroy(p);
        remove(path);
    }
}

static void test_not_monotonic(void) {
    wrProfile *p;
    char err[WR_ERR_MAX];
    RT_CHECK(load(bad("profile_nonmonotonic.txt"), WR_PROFILE_RAIL, &p, err, sizeof err) ==
                 WR_EFORMAT &&
             !p);
    RT_CHECK(strstr(err, "profile_nonmonotonic.txt:6:") != NULL &&
             strstr(err, "monotonic") != NULL);
}

static void test_nan(void) {
    wrProfile *p;
    char err[WR_ERR_MAX];
    RT_CHECK(load(bad("profile_nan.txt"), WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EFORMAT &&
             !p);
    RT_CHECK(strstr(err, "profile_nan.txt:5:") != NULL);
}

static void test_unknown_units(void) {
    wrProfile *p;
    char err[WR_ERR_MAX];
    RT_CHECK(load(bad("profile_units.prr"), WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) ==
                 WR_EFORMAT &&
             !p);
    RT_CHECK(strstr(err, "profile_units.prr:5:") != NULL && strstr(err, "unit") != NULL);
    RT_CHECK(load(bad("profile_units_factor.prr"), WR_PROFILE_KIND_FROM_FILE, &p, err,
                  sizeof err) == WR_EFORMAT &&
             !p);
    RT_CHECK(strstr(err, "profile_units_factor.prr:5:") != NULL &&
             strstr(err, "units.len.f") != NULL);
    RT_CHECK(load(bad("profile_units_plain.txt"), WR_PROFILE_RAIL, &p, err, sizeof err) ==
                 WR_EFORMAT &&
             !p);
    RT_CHECK(strstr(err, "profile_units_plain.txt:2:") != NULL && strstr(err, "furlong") != NULL);
}

static void test_malformed_line(void) {
    wrProfile *p;
    char err[WR_ERR_MAX];
    RT_CHECK(load(bad("profile_columns.txt"), WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EFORMAT &&
             !p);
    RT_CHECK(strstr(err, "profile_columns.txt:4:") != NULL);
}

/* Plausibility of the size (wr_profile.h, WR_PROFILE_WIDTH_MIN ..): the UIC60 file with its
 * units line saying m (or in) over mm data gives a rail 1000 (25.4) times too large: it is
 * WR_EFORMAT naming the file, the measured width and the likely cause; every profile file of
 * tests/data loads (the bounds are not too tight). */
static void test_implausible_size(void) {
    char path[300], err[WR_ERR_MAX];
    wrProfile *p = NULL;
    const char *good[3] = {"uic60_true.prr", "MBench_UIC60_v3.prr", "MBench_S1002_v3.prw"};
    for (int k = 0; k < 3; k++) {
        char src[512];
        snprintf(src, sizeof src, "%s/%s", RAILODE_TEST_DATA, good[k]);
        RT_CHECK(load(src, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_OK && p);
        wrProfileDestroy(p);
    }
    char src[512];
    snprintf(src, sizeof src, "%s/uic60_true.prr", RAILODE_TEST_DATA);
    const char *units[2] = {"units.len.f = 1.", "units.len = 'in'"};
    for (int k = 0; k < 2; k++) {
        snprintf(path, sizeof path, "%s/units%d.prr", gTmp, k);
        RT_CHECK(copyFile(src, path, -1, "units.len.f", units[k]));
        RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_EFORMAT && !p);
        RT_CHECK(strstr(err, path) != NULL && strstr(err, "implausible rail profile") != NULL &&
                 strstr(err, k == 0 ? "80.8718 m wide" : "2.05414 m wide") != NULL &&
                 strstr(err, "units?") != NULL);
        printf("  %s: %s\n", units[k], err + strlen(gTmp) + 1); /* without the random folder */
        remove(path);
    }
}

/* A rail file already canted (MBench_UIC60_v3.prr: "already canted" in its comment) is found
 * by its shape: wrProfileRailTilt about 1:40 and WR_WARN_RAIL_TILTED; turned back with
 * railCant = atan(1/40) its head is level (the residual is the file's digitising: measured
 * -5e-6 rad) and it no longer warns.  uic60_true.prr and the analytic 60E1 are level; a wheel
 * has no tilt.  Tolerances: the estimate's 0.003 rad bound (the centre line it uses moves by
 * < 1 mm with the cant on a R300 crown: 1/300) and 1e-3 rad for a level head (0.06 deg,
 * a tenth of the warning's threshold). */
static void test_rail_cant(void) {
    char path[512], err[WR_ERR_MAX];
    wrProfile *p = NULL;
    wrProfileFileDef d = wrDefaultProfileFileDef();
    RT_CHECK(d.railCant == 0.0);
    snprintf(path, sizeof path, "%s/MBench_UIC60_v3.prr", RAILODE_TEST_DATA);
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_OK && p);
    if (p) {
        double tilt = wrProfileRailTilt(p);
        printf("  MBench_UIC60_v3.prr as read: tilt %.5f rad (1:40 = %.5f), warnings %s\n", tilt,
               atan(1.0 / 40.0),
               wrProfileGetWarnings(p) ? wrWarningName(WR_WARN_RAIL_TILTED) : "none");
        RT_NEAR(tilt, atan(1.0 / 40.0), 0.003);
        RT_CHECK(wrProfileGetWarnings(p) == 1u << WR_WARN_RAIL_TILTED);
        wrProfileDestroy(p);
    }
    d.railCant = atan(1.0 / 40.0);
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_OK && p);
    if (p) {
        printf("  MBench_UIC60_v3.prr with railCant 1:40: tilt %.6f rad\n", wrProfileRailTilt(p));
        RT_NEAR(wrProfileRailTilt(p), 0.0, 1e-3);
        RT_CHECK(wrProfileGetWarnings(p) == 0);
        wrProfileDestroy(p);
    }
    d.railCant = 0.0;
    snprintf(path, sizeof path, "%s/uic60_true.prr", RAILODE_TEST_DATA);
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_OK && p);
    if (p) {
        RT_NEAR(wrProfileRailTilt(p), 0.0, 1e-3);
        RT_CHECK(wrProfileGetWarnings(p) == 0);
        wrProfileDestroy(p);
    }
    RT_CHECK(wrProfileCreate60E1(&p, err, sizeof err) == WR_OK && p);
    if (p) {
        RT_NEAR(wrProfileRailTilt(p), 0.0, 1e-3);
        RT_CHECK(wrProfileGetWarnings(p) == 0);
        wrProfileDestroy(p);
    }
    RT_CHECK(wrProfileCreateS1002(&p, err, sizeof err) == WR_OK && p);
    if (p) {
        RT_CHECK(isnan(wrProfileRailTilt(p)));
        wrProfileDestroy(p);
    }
    /* errors: out of range, a wheel (said by the def, or by the file's header) */
    d.railCant = 0.2;
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_EINVAL && !p);
    RT_CHECK(strstr(err, "wrProfileFileDef.railCant = 0.2 is out of range") != NULL);
    d.railCant = 0.025;
    d.kind = WR_PROFILE_WHEEL;
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_EINVAL && !p);
    RT_CHECK(strstr(err, "wrProfileFileDef.railCant") != NULL && strstr(err, "rail profiles only"));
    d.kind = WR_PROFILE_KIND_FROM_FILE;
    snprintf(path, sizeof path, "%s/MBench_S1002_v3.prw", RAILODE_TEST_DATA);
    RT_CHECK(wrProfileLoad(path, &d, &p, err, sizeof err) == WR_EINVAL && !p);
    RT_CHECK(strstr(err, path) && strstr(err, "wrProfileFileDef.railCant") &&
             strstr(err, "header says it is a wheel"));
}

/* A SIMPACK file cut inside its point block (no point.end, no spline.end) is WR_EFORMAT
 * naming the file and its last line, never a partial profile; cut after point.end (no
 * spline.end) likewise. */
static void test_truncated_simpack(void) {
    char src[512], path[300], err[WR_ERR_MAX];
    wrProfile *p = NULL;
    snprintf(src, sizeof src, "%s/MBench_S1002_v3.prw", RAILODE_TEST_DATA);
    snprintf(path, sizeof path, "%s/cut.prw", gTmp);
    RT_CHECK(copyFile(src, path, 120, NULL, NULL));
    RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_EFORMAT && !p);
    char where[320];
    snprintf(where, sizeof where, "%s:120:", path);
    RT_CHECK(strstr(err, where) != NULL && strstr(err, "point.end") != NULL);
    printf("  cut at line 120: %s\n", err + strlen(gTmp) + 1);
    /* the same file up to its point.end (line 443), without the spline.end of line 444 */
    RT_CHECK(copyFile(src, path, 443, NULL, NULL));
    RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_EFORMAT && !p);
    RT_CHECK(strstr(err, "spline.end") != NULL);
    RT_CHECK(copyFile(src, path, 444, NULL, NULL));
    RT_CHECK(load(path, WR_PROFILE_KIND_FROM_FILE, &p, err, sizeof err) == WR_OK && p);
    wrProfileDestroy(p);
    remove(path);
}

/* Binary input is "not a profile file" naming the line of the first binary byte (not a
 * line-length complaint); a directory is named as one (not "read error"). */
static void test_binary_and_directory(void) {
    char path[300], err[WR_ERR_MAX];
    wrProfile *p = NULL;
    snprintf(path, sizeof path, "%s/binary.prr", gTmp);
    FILE *f = fopen(path, "wb");
    RT_CHECK(f != NULL);
    if (!f) return;
    fputs("header.begin\n  type = 0\n", f);
    for (int i = 0; i < 3000; i++)
        fputc((i * 37) & 0xff, f); /* bytes 0..255, no line of text */
    fclose(f);
    RT_CHECK(load(path, WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EFORMAT && !p);
    RT_CHECK(strstr(err, "binary.prr:3:") != NULL && strstr(err, "not a profile file") != NULL);
    printf("  binary: %s\n", err + strlen(gTmp) + 1);
    remove(path);
    RT_CHECK(load(gTmp, WR_PROFILE_RAIL, &p, err, sizeof err) == WR_EIO && !p);
    RT_CHECK(strstr(err, gTmp) != NULL && strstr(err, "is a directory") != NULL);
}

int main(int argc, char **argv) {
    snprintf(gTmp, sizeof gTmp, "/tmp/railode_profile_io_XXXXXX");
    if (!mkdtemp(gTmp)) {
        perror("mkdtemp");
        return 1;
    }
    RT_RUN(test_simpack_transformations);
    RT_RUN(test_plain_files);
    RT_RUN(test_vertical_sides);
    RT_RUN(test_kind_mismatch);
    RT_RUN(test_missing_file);
    RT_RUN(test_empty_file);
    RT_RUN(test_zero_bytes);
    RT_RUN(test_points_collapse);
    RT_RUN(test_dist_min_range);
    RT_RUN(test_transformed_overflow);
    RT_RUN(test_bad_spline_def);
    RT_RUN(test_plain_units);
    RT_RUN(test_not_monotonic);
    RT_RUN(test_nan);
    RT_RUN(test_unknown_units);
    RT_RUN(test_malformed_line);
    RT_RUN(test_implausible_size);
    RT_RUN(test_truncated_simpack);
    RT_RUN(test_binary_and_directory);
    RT_RUN(test_rail_cant);
    rmdir(gTmp);
    return rtFinish();
}
