/* conicity.c - contact geometry functions and equivalent conicity of a wheelset on its track.
 *
 * Shows: the rigid-wheelset contact geometry (wr_geometry.h) of a wheel profile on a rail
 * profile over the lateral shift, printed as CSV (rolling radius difference, contact
 * angles, contact positions, roll), and the equivalent conicity (EN 15302 via Klingel's
 * wavelength) at an amplitude.  Scalar results follow the table as "# name value unit"
 * lines.  With gnuplot on PATH it also writes a PNG of dr(y) and the contact positions.
 *
 *   conicity                                   S1002 on 60E1 1:40, 1435/1360, r0 = 460 mm
 *   conicity --wheel my.prw --rail my.prr --inclination 20 --amplitude 4
 *   conicity --help
 *
 * Sections: options, set-up, sweep, output (CSV, scalars, plot), shutdown. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "wr_geometry.h"
#include "wr_profile.h"

typedef struct {
    const char *wheel, *rail, *plot;
    double gauge, flangeBack, incl, radius, amplitude, ymax, step, band, search;
    int noPlot, timing;
} options;

static void usage(FILE *f) {
    fprintf(
        f,
        "usage: conicity [options]\n"
        "  --wheel s1002|FILE     wheel profile: analytic S1002 (default) or a .prw / two-column "
        "file\n"
        "  --rail 60e1|FILE       rail profile: analytic 60E1 (default) or a .prr / two-column "
        "file (untilted)\n"
        "  --gauge MM             track gauge, mm, 1000..1700 (1435)\n"
        "  --flange-back MM       flange-back spacing, mm, 900..1700 (1360)\n"
        "  --inclination N        rail inclination 1:N toward the track centre, N >= 10, 0 = none "
        "(40)\n"
        "  --radius MM            nominal wheel radius, mm, 200..800 (460)\n"
        "  --amplitude MM         amplitude of the equivalent conicity, mm, 0.5..10 (3)\n"
        "  --ymax MM              lateral shift range -ymax..ymax, mm, 1..12 (10)\n"
        "  --step MM              shift step of the table, mm, 0.001..1 (0.05)\n"
        "  --search-step MM       contact search grid along the wheel, mm, 0.01..2 (0.1)\n"
        "  --band MM              contact zone band, mm, 0.0001..1 (0.02)\n"
        "  --plot FILE.png        plot file (conicity.png); written only when gnuplot is on PATH\n"
        "  --no-plot              do not plot\n"
        "  --no-timing            skip the contact search timing\n"
        "  --help                 this text\n"
        "Files in mm with the SIMPACK header honoured; see wr_profile.h for the conventions.\n"
        "Output: CSV on stdout (lengths mm, angles rad), then '# name value unit' lines;\n"
        "flange_contact_shift is 'none -' when no flange contact occurs within --ymax;\n"
        "dr_at_amplitude is interpolated linearly in the table.  --amplitude must not exceed\n"
        "the table's last shift, the largest multiple of --step not above --ymax.\n");
}

static int number(const char *opt, const char *s, double lo, double hi, double *v) {
    char *end;
    double x = s ? strtod(s, &end) : 0;
    if (!s || end == s || *end || !(x >= lo && x <= hi)) {
        fprintf(stderr, "conicity: %s needs a number in %g .. %g, got '%s'\n", opt, lo, hi,
                s ? s : "");
        return 0;
    }
    *v = x;
    return 1;
}

static int parse(int argc, char **argv, options *o) {
    *o = (options){"s1002", "60e1", "conicity.png", 1435, 1360, 40, 460,
                   3,       10,     0.05,           0.02, 0.1,  0,  1};
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        int ok = 1, takes = 1;
        if (!strcmp(a, "--help")) {
            usage(stdout);
            exit(0);
        } else if (!strcmp(a, "--wheel")) {
            if (v)
                o->wheel = v;
            else
                ok = 0;
        } else if (!strcmp(a, "--rail")) {
            if (v)
                o->rail = v;
            else
                ok = 0;
        } else if (!strcmp(a, "--plot")) {
            if (v)
                o->plot = v;
            else
                ok = 0;
        } else if (!strcmp(a, "--gauge"))
            ok = number(a, v, 1000, 1700, &o->gauge);
        else if (!strcmp(a, "--flange-back"))
            ok = number(a, v, 900, 1700, &o->flangeBack);
        else if (!strcmp(a, "--inclination"))
            ok = number(a, v, 0, 1e6, &o->incl) && (o->incl == 0 || o->incl >= 10);
        else if (!strcmp(a, "--radius"))
            ok = number(a, v, 200, 800, &o->radius);
        else if (!strcmp(a, "--amplitude"))
            ok = number(a, v, 0.5, 10, &o->amplitude);
        else if (!strcmp(a, "--ymax"))
            ok = number(a, v, 1, 12, &o->ymax);
        else if (!strcmp(a, "--step"))
            ok = number(a, v, 0.001, 1, &o->step);
        else if (!strcmp(a, "--search-step"))
            ok = number(a, v, 0.01, 2, &o->search);
        else if (!strcmp(a, "--band"))
            ok = number(a, v, 0.0001, 1, &o->band);
        else if (!strcmp(a, "--no-plot")) {
            o->noPlot = 1;
            takes = 0;
        } else if (!strcmp(a, "--no-timing")) {
            o->timing = 0;
            takes = 0;
        } else {
            fprintf(stderr, "conicity: unknown option '%s' (see --help)\n", a);
            return 0;
        }
        if (!ok) {
            if (!v)
                fprintf(stderr, "conicity: %s needs a value\n", a);
            else if (!strcmp(a, "--inclination"))
                fprintf(stderr, "conicity: --inclination N needs N >= 10 or 0\n");
            return 0;
        }
        i += takes;
    }
    /* the table ends at its last whole step (the sweep's `half`), which may lie below ymax */
    double yEnd = floor(o->ymax / o->step + 1e-9) * o->step;
    if (o->amplitude > yEnd) {
        fprintf(stderr,
                "conicity: --amplitude %g mm exceeds the table's last shift %g mm (--ymax %g mm "
                "in whole --step %g mm)\n",
                o->amplitude, yEnd, o->ymax, o->step);
        return 0;
    }
    return 1;
}

static wrProfile *profile(const char *name, wrProfileKind kind) {
    wrProfile *p = NULL;
    char err[WR_ERR_MAX] = "";
    wrStatus st;
    if (kind == WR_PROFILE_WHEEL && !strcmp(name, "s1002"))
        st = wrProfileCreateS1002(&p, err, sizeof err);
    else if (kind == WR_PROFILE_RAIL && !strcmp(name, "60e1"))
        st = wrProfileCreate60E1(&p, err, sizeof err);
    else {
        wrProfileFileDef d = wrDefaultProfileFileDef();
        d.kind = kind;
        st = wrProfileLoad(name, &d, &p, err, sizeof err);
    }
    if (st != WR_OK) fprintf(stderr, "conicity: %s\n", err);
    return p;
}

static int onPath(const char *prog) {
    const char *path = getenv("PATH");
    char buf[4096];
    while (path && *path) {
        const char *c = strchr(path, ':');
        size_t n = c ? (size_t)(c - path) : strlen(path);
        snprintf(buf, sizeof buf, "%.*s/%s", (int)n, path, prog);
        if (access(buf, X_OK) == 0) return 1;
        path = c ? c + 1 : NULL;
    }
    return 0;
}

static double now(void) {
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv) {
    /* options */
    options o;
    if (!parse(argc, argv, &o)) return 2;

    /* set-up */
    wrProfile *wheel = profile(o.wheel, WR_PROFILE_WHEEL), *rail = profile(o.rail, WR_PROFILE_RAIL);
    if (!wheel || !rail) { /* a bad --wheel / --rail value */
        wrProfileDestroy(wheel);
        wrProfileDestroy(rail);
        return 2;
    }
    wrTrackDef tdef = wrDefaultTrackDef(); /* an ideal straight track */
    tdef.gauge = o.gauge * 1e-3;
    tdef.railInclination = o.incl > 0 ? atan(1.0 / o.incl) : 0.0;
    wrGeometryDef def = wrDefaultGeometryDef();
    def.flangeBackSpacing = o.flangeBack * 1e-3;
    def.wheelRadius = o.radius * 1e-3;
    def.searchStep = o.search * 1e-3;
    def.contactBand = o.band * 1e-3;
    char err[WR_ERR_MAX] = "";
    wrTrack *track = NULL;
    wrWheelset *ws = NULL;
    if (wrTrackCreate(&tdef, &track, err, sizeof err) != WR_OK ||
        wrWheelsetCreate(&def, track, wheel, wheel, rail, rail, &ws, err, sizeof err) != WR_OK) {
        fprintf(stderr, "conicity: %s\n", err);
        wrTrackDestroy(track);
        wrProfileDestroy(wheel);
        wrProfileDestroy(rail);
        return 1;
    }

    /* sweep: from 0 outward on each side so that each solution starts from its neighbour */
    size_t half = (size_t)floor(o.ymax / o.step + 1e-9), n = 2 * half + 1;
    double *y = malloc(n * sizeof *y), *dr = malloc(n * sizeof *dr);
    wrGeometryRow *rows = malloc(n * sizeof *rows);
    double *yneg = malloc((half + 1) * sizeof *yneg);
    wrGeometryRow *rneg = malloc((half + 1) * sizeof *rneg);
    wrStatus st = WR_OK;
    int rc = 0;
    if (!y || !dr || !rows || !yneg || !rneg) {
        fprintf(stderr, "conicity: out of memory\n");
        rc = 1;
        goto shutdown;
    }
    for (size_t i = 0; i < n; i++)
        y[i] = ((double)i - (double)half) * o.step * 1e-3;
    for (size_t k = 0; k <= half; k++)
        yneg[k] = -y[half + k];
    double t0 = now();
    if (wrWheelsetGeometryFunctions(ws, y + half, half + 1, rows + half, err, sizeof err) !=
            WR_OK ||
        wrWheelsetGeometryFunctions(ws, yneg, half + 1, rneg, err, sizeof err) != WR_OK) {
        fprintf(stderr, "conicity: %s\n", err);
        rc = 1;
        goto shutdown;
    }
    for (size_t k = 1; k <= half; k++)
        rows[half - k] = rneg[k];
    double tSweep = now() - t0;
    for (size_t i = 0; i < n; i++)
        dr[i] = rows[i].dr;

    /* output: CSV */
    printf("y_mm,z_mm,roll_mrad,dr_mm,rL_mm,rR_mm,gammaL_rad,gammaR_rad,yL_mm,yR_mm,sL_mm,sR_mm,"
           "uL_mm,uR_mm,nL,nR,flangeL,flangeR\n");
    for (size_t i = 0; i < n; i++) {
        const wrGeometryRow *r = &rows[i];
        printf(
            "%.4f,%.6f,%.6f,%.6f,%.5f,%.5f,%.6f,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%d,%d,%d,%d\n",
            r->y * 1e3, r->z * 1e3, r->roll * 1e3, r->dr * 1e3, r->rollingRadiusL * 1e3,
            r->rollingRadiusR * 1e3, r->contactAngleL, r->contactAngleR, r->trackYL * 1e3,
            r->trackYR * 1e3, r->wheelSL * 1e3, r->wheelSR * 1e3, r->railUL * 1e3, r->railUR * 1e3,
            r->nL, r->nR, r->flangeL, r->flangeR);
    }

    /* output: scalars */
    double lambda = NAN, L = NAN;
    st = wrEquivalentConicity(y, dr, n, o.amplitude * 1e-3, def.wheelRadius,
                              wrWheelsetHalfTapingDistance(ws), &lambda, &L, err, sizeof err);
    if (st != WR_OK) fprintf(stderr, "conicity: equivalent conicity: %s\n", err);
    double yFlange = NAN;
    for (size_t k = 0; k <= half; k++)
        if (rows[half + k].flangeL) {
            yFlange = y[half + k];
            break;
        }
    printf("# wheel %s -\n# rail %s -\n", wrProfileGetName(wheel), wrProfileGetName(rail));
    printf("# gauge %.1f mm\n# flange_back_spacing %.1f mm\n# rail_inclination %.7f rad\n", o.gauge,
           o.flangeBack, wrTrackRailInclination(track));
    printf("# wheel_radius %.1f mm\n# half_taping_distance %.1f mm\n", o.radius,
           wrWheelsetHalfTapingDistance(ws) * 1e3);
    printf("# amplitude %.3f mm\n# equivalent_conicity %.4f -\n# klingel_wavelength %.3f m\n",
           o.amplitude, lambda, L);
    if (isnan(yFlange))
        printf("# flange_contact_shift none -\n"); /* no flange contact within ymax */
    else
        printf("# flange_contact_shift %.3f mm\n", yFlange * 1e3);
    /* dr at the amplitude: linear interpolation between the table's shifts; the table ends at
       half * step <= ymax, so an amplitude beyond its last shift has no value */
    double ya = o.amplitude * 1e-3;
    size_t ka = (size_t)floor(ya / (o.step * 1e-3));
    if (ka >= half && ya > y[n - 1])
        printf("# dr_at_amplitude none -\n");
    else {
        if (ka >= half) ka = half - 1;
        double t = (ya - y[half + ka]) / (y[half + ka + 1] - y[half + ka]);
        printf("# dr_at_amplitude %.5f mm\n",
               ((1.0 - t) * rows[half + ka].dr + t * rows[half + ka + 1].dr) * 1e3);
    }
    printf("# sweep_time %.3f s\n# rows %zu -\n", tSweep, n);

    /* timing of the single-wheel contact search (the dynamics path) */
    if (o.timing) {
        wrWheelsetPose p = {0.003, 0, 0, 0.002};
        wrContactSet Ls, Rs;
        int reps = 2000;
        double t1 = now();
        for (int r = 0; r < reps; r++) {
            p.y = 0.003 + 1e-6 * (r % 100);
            wrWheelsetContact(ws, &p, &Ls, &Rs, err, sizeof err);
        }
        double per = (now() - t1) / (2.0 * reps);
        printf("# contact_search_time_per_wheel %.2f us\n", per * 1e6);
        p.y = 0.003;
        p.yaw = 0;
        p.z = 0;
        t1 = now();
        for (int r = 0; r < 50; r++) {
            p.y = 0.003 + 1e-6 * r;
            wrWheelsetEquilibrium(ws, &p, NULL, NULL, err, sizeof err);
        }
        printf("# equilibrium_solve_time %.1f us\n", (now() - t1) / 50 * 1e6);
    }

    /* output: plot */
    if (!o.noPlot && onPath("gnuplot")) {
        char dat[] = "/tmp/conicity_XXXXXX";
        int fd = mkstemp(dat);
        FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
        if (f) {
            for (size_t i = 0; i < n; i++)
                fprintf(f, "%g %g %g %g\n", rows[i].y * 1e3, rows[i].dr * 1e3,
                        rows[i].wheelSL * 1e3, rows[i].wheelSR * 1e3);
            fclose(f);
            FILE *g = popen("gnuplot", "w");
            if (g) {
                fprintf(g,
                        "set terminal pngcairo size 900,700\nset output '%s'\nset multiplot layout "
                        "2,1\n"
                        "set grid\nset xlabel 'lateral shift y [mm]'\nset ylabel 'dr [mm]'\n"
                        "set title '%s on %s: equivalent conicity %.3f at %.1f mm'\n"
                        "plot '%s' u 1:2 w l t 'dr = rL - rR'\n"
                        "set ylabel 'wheel profile coordinate [mm]'\nset title ''\n"
                        "plot '%s' u 1:3 w l t 'left wheel', '' u 1:4 w l t 'right wheel'\n"
                        "unset multiplot\n",
                        o.plot, wrProfileGetName(wheel), wrProfileGetName(rail), lambda,
                        o.amplitude, dat, dat);
                if (pclose(g) == 0) printf("# plot %s -\n", o.plot);
            }
            remove(dat);
        }
    }

    if (st != WR_OK) rc = 1;

shutdown:
    free(y);
    free(dr);
    free(rows);
    free(yneg);
    free(rneg);
    wrWheelsetDestroy(ws);
    wrTrackDestroy(track);
    wrProfileDestroy(wheel);
    wrProfileDestroy(rail);
    return rc;
}
