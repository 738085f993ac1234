/* conicity.c - contact geometry functions and equivalent conicity of a wheelset on its track.
 *
 * Shows: the rigid-wheelset contact geometry (wr_geometry.h) of a wheel profile on a rail
 * profile over the lateral shift, printed as CSV (rolling radius difference, contact
 * angles, contact positions, roll), and the equivalent conicity (EN 15302 via Klingel's
 * wavelength) at an amplitude.  Scalar results follow the table as "# name value unit"
 * lines.  With --plot FILE.png (and gnuplot on PATH) it also writes a PNG of dr(y) and the
 * contact positions, under a temporary name renamed to FILE.png when complete; an existing
 * FILE.png is replaced only with --force.
 *
 *   conicity                                   S1002 on 60E1 1:40, 1435/1360, r0 = 460 mm
 *   conicity --wheel my.prw --rail my.prr --inclination 20 --amplitude-mm 4
 *   conicity --help
 *
 * Sections: options, set-up, sweep, output (CSV, scalars, plot), shutdown. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli.h"
#include "wr_geometry.h"
#include "wr_profile.h"

typedef struct {
    const char *wheel, *rail, *plot;
    double gauge, flangeBack, incl, radius, amplitude, ymax, step, band, search; /* mm */
    int force, timing;
} options;

enum {
    O_WHEEL,
    O_RAIL,
    O_GAUGE,
    O_FLANGE_BACK,
    O_INCLINATION,
    O_RADIUS,
    O_AMPLITUDE,
    O_YMAX,
    O_STEP,
    O_SEARCH_STEP,
    O_BAND,
    O_PLOT,
    O_FORCE,
    O_TIMING,
    O_COUNT
};
static const cliOption kOptions[O_COUNT] = {
    {"wheel", 1},       {"rail", 1},           {"gauge-mm", 1},     {"flange-back-mm", 1},
    {"inclination", 1}, {"radius-mm", 1},      {"amplitude-mm", 1}, {"ymax-mm", 1},
    {"step-mm", 1},     {"search-step-mm", 1}, {"band-mm", 1},      {"plot", 1},
    {"force", 0},       {"timing", 0}};

static void usage(FILE *f) {
    fprintf(
        f,
        "usage: conicity [options]\n"
        "Contact geometry of a wheelset on its track over the lateral shift (CSV on stdout)\n"
        "and the equivalent conicity (EN 15302).  Lengths in mm, as the option names say.\n"
        "  --wheel s1002|FILE       wheel profile: analytic S1002 (default) or a .prw /\n"
        "                           two-column file\n"
        "  --rail 60e1|FILE         rail profile: analytic 60E1 (default) or a .prr / two-column\n"
        "                           file (untilted)\n"
        "  --gauge-mm MM            track gauge, mm, [1000, 1700] (1435)\n"
        "  --flange-back-mm MM      flange-back spacing, mm, [900, 1700] (1360); with the gauge:\n"
        "                           gauge - 2 taping offset (70) - 100 <= flange-back <= gauge\n"
        "  --inclination N          rail inclination 1:N toward the track centre, 0 (none) or\n"
        "                           [10, 1e6] (40)\n"
        "  --radius-mm MM           nominal wheel radius, mm, [200, 800] (460)\n"
        "  --amplitude-mm MM        amplitude of the equivalent conicity, mm, [0.5, 10] (3);\n"
        "                           below the table's last shift, the largest multiple of\n"
        "                           --step-mm not above --ymax-mm\n"
        "  --ymax-mm MM             lateral shift range -ymax..ymax, mm, [1, 12] (10)\n"
        "  --step-mm MM             shift step of the table, mm, [0.001, 1] (0.05)\n"
        "  --search-step-mm MM      contact search grid along the wheel, mm, [0.01, 2] (0.1)\n"
        "  --band-mm MM             contact zone band, mm, [0.0001, 1] (0.02)\n"
        "  --plot FILE.png          also plot dr(y) and the contact positions into FILE.png\n"
        "                           (needs gnuplot on PATH); FILE.png must not exist\n"
        "  --force                  with --plot: replace an existing FILE.png\n"
        "  --timing                 also print the sweep time and the contact search and\n"
        "                           equilibrium solve times ('# ..._time' lines)\n"
        "  -h, --help               this text\n"
        "Files in mm with the SIMPACK header honoured; see wr_profile.h for the conventions.\n"
        "Output: CSV on stdout (lengths mm, angles rad), then '# name value unit' lines;\n"
        "flange_contact_shift is 'none -' when no flange contact occurs within --ymax-mm;\n"
        "dr_at_amplitude is interpolated linearly in the table.  Everything is computed\n"
        "before anything is printed: a failure prints only its error.\n");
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

/* Parses the options into o; returns -1 to go on, else the exit code. */
static int parse(int argc, char **argv, options *o) {
    *o = (options){"s1002", "60e1", NULL, 1435, 1360, 40, 460, 3, 10, 0.05, 0.02, 0.1, 0, 0};
    cliParser p;
    cliParserInit(&p, "conicity", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    int ok = 1;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k); /* after --help, or a bad option */
        switch (k) {
        case O_WHEEL:
            o->wheel = v;
            break;
        case O_RAIL:
            o->rail = v;
            break;
        case O_PLOT:
            o->plot = v;
            break;
        case O_GAUGE:
            ok = cliParseNumber(&p, k, v, 1000, 1700, CLI_CLOSED, &o->gauge);
            break;
        case O_FLANGE_BACK:
            ok = cliParseNumber(&p, k, v, 900, 1700, CLI_CLOSED, &o->flangeBack);
            break;
        case O_INCLINATION:
            ok = cliParseNumber(&p, k, v, 0, 1e6, CLI_CLOSED, &o->incl);
            if (ok && o->incl != 0 && o->incl < 10)
                ok = !cliUsageError(&p,
                                    "--inclination %s is out of range, expected 0 (none) or "
                                    "[10, 1e+06] (1:10 is 0.0997 rad, the library's 0.1 rad)",
                                    v);
            break;
        case O_RADIUS:
            ok = cliParseNumber(&p, k, v, 200, 800, CLI_CLOSED, &o->radius);
            break;
        case O_AMPLITUDE:
            ok = cliParseNumber(&p, k, v, 0.5, 10, CLI_CLOSED, &o->amplitude);
            break;
        case O_YMAX:
            ok = cliParseNumber(&p, k, v, 1, 12, CLI_CLOSED, &o->ymax);
            break;
        case O_STEP:
            ok = cliParseNumber(&p, k, v, 0.001, 1, CLI_CLOSED, &o->step);
            break;
        case O_SEARCH_STEP:
            ok = cliParseNumber(&p, k, v, 0.01, 2, CLI_CLOSED, &o->search);
            break;
        case O_BAND:
            ok = cliParseNumber(&p, k, v, 0.0001, 1, CLI_CLOSED, &o->band);
            break;
        case O_FORCE:
            o->force = 1;
            break;
        case O_TIMING:
            o->timing = 1;
            break;
        }
    }
    if (!ok || cliRequires(&p, O_FORCE, O_PLOT, "it replaces an existing plot file"))
        return CLI_EXIT_USAGE;
    struct stat st;
    if (o->plot && strchr(o->plot, '\''))
        return cliUsageError(&p, "--plot '%s': the name must not contain a quote (')", o->plot);
    if (o->plot && lstat(o->plot, &st) == 0 && (!o->force || !S_ISREG(st.st_mode)))
        return cliUsageError(&p, "--plot %s exists: %s", o->plot,
                             S_ISREG(st.st_mode) ? "give a new name, or --force to replace it"
                                                 : "it is not a file");
    if (o->plot && !onPath("gnuplot"))
        return cliUsageError(&p, "--plot %s: gnuplot is not on PATH", o->plot);
    /* the flange backs must sit inside the gauge with the treads on the rails: the check of
     * wrGeometryDef (geometry.c) in the options' terms, with its default taping offset */
    double taping = wrDefaultGeometryDef().tapingOffset * 1e3;
    if (o->flangeBack + 2.0 * taping < o->gauge - 100.0 || o->flangeBack > o->gauge)
        return cliUsageError(&p,
                             "--flange-back-mm %g does not fit --gauge-mm %g: expected gauge - "
                             "%g <= flange-back <= gauge (taping offset %g mm at each wheel)",
                             o->flangeBack, o->gauge, 2.0 * taping + 100.0, taping);
    /* the table ends at its last whole step (the sweep's `half`), which may lie below ymax;
     * the conicity's motion turns at -amplitude, which must lie inside the table */
    double yEnd = floor(o->ymax / o->step + 1e-9) * o->step;
    if (o->amplitude >= yEnd)
        return cliUsageError(&p,
                             "--amplitude-mm %g is not below the table's last shift %g mm "
                             "(--ymax-mm %g in whole --step-mm %g)",
                             o->amplitude, yEnd, o->ymax, o->step);
    return -1;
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
    if (st != WR_OK)
        fprintf(stderr, "conicity: --%s %s: %s\n", kind == WR_PROFILE_WHEEL ? "wheel" : "rail",
                name, err);
    return p;
}

int main(int argc, char **argv) {
    /* options */
    options o;
    int rc = parse(argc, argv, &o);
    if (rc >= 0) return rc;
    rc = CLI_EXIT_OK;

    /* set-up */
    wrProfile *wheel = profile(o.wheel, WR_PROFILE_WHEEL), *rail = profile(o.rail, WR_PROFILE_RAIL);
    if (!wheel || !rail) { /* a bad --wheel / --rail value */
        wrProfileDestroy(wheel);
        wrProfileDestroy(rail);
        return CLI_EXIT_USAGE;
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
        return 1; /* the options are checked: what fails here is the profiles' geometry */
    }

    /* sweep: from 0 outward on each side so that each solution starts from its neighbour */
    size_t half = (size_t)floor(o.ymax / o.step + 1e-9), n = 2 * half + 1;
    double *y = malloc(n * sizeof *y), *dr = malloc(n * sizeof *dr);
    wrGeometryRow *rows = malloc(n * sizeof *rows);
    double *yneg = malloc((half + 1) * sizeof *yneg);
    wrGeometryRow *rneg = malloc((half + 1) * sizeof *rneg);
    wrStatus st = WR_OK;
    if (!y || !dr || !rows || !yneg || !rneg) {
        fprintf(stderr, "conicity: out of memory\n");
        rc = 1;
        goto shutdown;
    }
    for (size_t i = 0; i < n; i++)
        y[i] = ((double)i - (double)half) * o.step * 1e-3;
    for (size_t k = 0; k <= half; k++)
        yneg[k] = -y[half + k];
    double t0 = cliNow();
    if (wrWheelsetGeometryFunctions(ws, y + half, half + 1, rows + half, err, sizeof err) !=
            WR_OK ||
        wrWheelsetGeometryFunctions(ws, yneg, half + 1, rneg, err, sizeof err) != WR_OK) {
        fprintf(stderr, "conicity: %s\n", err);
        rc = 1;
        goto shutdown;
    }
    for (size_t k = 1; k <= half; k++)
        rows[half - k] = rneg[k];
    double tSweep = cliNow() - t0;
    for (size_t i = 0; i < n; i++)
        dr[i] = rows[i].dr;

    /* the equivalent conicity before any output: a failure prints only its error */
    double lambda = NAN, L = NAN;
    st = wrEquivalentConicity(y, dr, n, o.amplitude * 1e-3, def.wheelRadius,
                              wrWheelsetHalfTapingDistance(ws), &lambda, &L, err, sizeof err);
    if (st != WR_OK) {
        fprintf(stderr, "conicity: equivalent conicity at --amplitude-mm %g: %s\n", o.amplitude,
                err);
        rc = CLI_EXIT_FAILED;
        goto shutdown;
    }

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
    if (o.timing) printf("# sweep_time %.3f s\n", tSweep);
    printf("# rows %zu -\n", n);

    /* timing of the single-wheel contact search (the dynamics path) */
    if (o.timing) {
        wrWheelsetPose p = {0.003, 0, 0, 0.002};
        wrContactSet Ls, Rs;
        int reps = 2000;
        double t1 = cliNow();
        for (int r = 0; r < reps; r++) {
            p.y = 0.003 + 1e-6 * (r % 100);
            wrWheelsetContact(ws, &p, &Ls, &Rs, err, sizeof err);
        }
        double per = (cliNow() - t1) / (2.0 * reps);
        printf("# contact_search_time_per_wheel %.2f us\n", per * 1e6);
        p.y = 0.003;
        p.yaw = 0;
        p.z = 0;
        t1 = cliNow();
        for (int r = 0; r < 50; r++) {
            p.y = 0.003 + 1e-6 * r;
            wrWheelsetEquilibrium(ws, &p, NULL, NULL, err, sizeof err);
        }
        printf("# equilibrium_solve_time %.1f us\n", (cliNow() - t1) / 50 * 1e6);
    }

    /* output: plot, into a temporary file renamed when gnuplot succeeded */
    if (o.plot) {
        char tmp[4200];
        snprintf(tmp, sizeof tmp, "%s.%ld.partial", o.plot, (long)getpid());
        char dat[] = "/tmp/conicity_XXXXXX";
        int fd = mkstemp(dat);
        FILE *f = fd >= 0 ? fdopen(fd, "w") : NULL;
        int plotted = 0;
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
                        tmp, wrProfileGetName(wheel), wrProfileGetName(rail), lambda, o.amplitude,
                        dat, dat);
                plotted = pclose(g) == 0 && rename(tmp, o.plot) == 0;
                if (plotted) printf("# plot %s -\n", o.plot);
            }
            remove(dat);
        }
        if (!plotted) {
            fprintf(stderr, "conicity: --plot %s: gnuplot did not write the plot\n", o.plot);
            remove(tmp);
            rc = CLI_EXIT_FAILED;
        }
    }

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
    return cliFinishOutput("conicity", rc);
}
