/* conicity.c - contact geometry functions and equivalent conicity of a wheelset on its track.
 *
 * Shows: the rigid-wheelset contact geometry (wr_geometry.h) of a wheel profile on a rail
 * profile over the lateral shift, printed as CSV (rolling radius difference, contact
 * angles, contact positions, roll), and the equivalent conicity (EN 15302 via Klingel's
 * wavelength) at an amplitude, centred on the equilibrium dr(y0) = 0 with the amplitude
 * half the peak-to-peak motion (wr_geometry.h; printed as conicity_equilibrium and the
 * turning points conicity_y_minus, conicity_y_plus).  Scalar results follow the table as "# name
 * value unit" lines.  With --plot FILE.png (and gnuplot on PATH) it also writes a PNG of dr(y) and
 * the contact positions, under a temporary name renamed to FILE.png when complete; an existing
 * FILE.png is replaced only with --force.
 *
 *   conicity                                   S1002 on 60E1 1:40, 1435/1360, r0 = 460 mm
 *   conicity --wheel my.prw --rail my.prr --inclination 20 --amplitude-mm 4
 *   conicity --help
 *
 * Sections: options, set-up, sweep, output (CSV, scalars, plot), shutdown. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli.h"
#include "wr_geometry.h"
#include "wr_profile.h"

typedef struct {
    const char *wheel, *rail, *plot;
    double gauge, flangeBack, incl, radius, amplitude, ymax, step, band, search; /* mm */
    int force, timing;
    int wheelMirrorY, wheelMirrorZ, railMirrorY, railMirrorZ; /* the readers' mirrors */
    double railCant; /* 1:N already in the rail file, 0 none; used when railCantGiven */
    int railCantGiven;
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
    O_WHEEL_MIRROR_Y,
    O_WHEEL_MIRROR_Z,
    O_RAIL_MIRROR_Y,
    O_RAIL_MIRROR_Z,
    O_RAIL_CANT,
    O_COUNT
};
static const cliOption kOptions[O_COUNT] = {
    {"wheel", 1},         {"rail", 1},           {"gauge-mm", 1},       {"flange-back-mm", 1},
    {"inclination", 1},   {"radius-mm", 1},      {"amplitude-mm", 1},   {"ymax-mm", 1},
    {"step-mm", 1},       {"search-step-mm", 1}, {"band-mm", 1},        {"plot", 1},
    {"force", 0},         {"timing", 0},         {"wheel-mirror-y", 0}, {"wheel-mirror-z", 0},
    {"rail-mirror-y", 0}, {"rail-mirror-z", 0},  {"rail-cant", 1}};

static void usage(FILE *f) {
    fprintf(
        f,
        "usage: conicity [options]\n"
        "Contact geometry of a wheelset on its track over the lateral shift (CSV on stdout)\n"
        "and the equivalent conicity (EN 15302).  Lengths in mm, as the option names say.\n"
        "  --wheel s1002|FILE       wheel profile: analytic S1002 (default) or a .prw /\n"
        "                           two-column file\n"
        "  --rail 60e1|FILE         rail profile: analytic 60E1 (default) or a .prr / two-column\n"
        "                           file (untilted, or say its cant with --rail-cant)\n"
        "  --wheel-mirror-y, --wheel-mirror-z, --rail-mirror-y, --rail-mirror-z\n"
        "                           with a profile file: mirror its y (z) after the file's\n"
        "                           own transformations, for a file in another convention\n"
        "                           than wr_profile.h's (y toward the field side, z down)\n"
        "  --rail-cant N            with a rail file: the file is already canted 1:N toward\n"
        "                           the track centre; it is turned back before --inclination\n"
        "                           cants it.  0 (none) or [10, 1e6].  A rail file whose head\n"
        "                           looks tilted (WR_WARN_RAIL_TILTED, wr_profile.h) is\n"
        "                           refused (exit 2) unless --rail-cant is given; with\n"
        "                           --rail-cant 0 it is used as it is and the warning is\n"
        "                           listed in '# warnings'\n"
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
        "                           (needs gnuplot on PATH); FILE.png must not exist.  It is\n"
        "                           written as FILE.png.PID.partial (its data in\n"
        "                           $TMPDIR/conicity_XXXXXX, default /tmp), renamed when\n"
        "                           complete; SIGINT/SIGTERM/SIGHUP remove both and end the\n"
        "                           program by that signal (exit status 128 + signal number)\n"
        "  --force                  with --plot: replace an existing FILE.png\n"
        "  --timing                 also print the sweep time and the contact search and\n"
        "                           equilibrium solve times ('# ..._time' lines)\n");
    fprintf(
        f,
        "  -h, --help               this text\n"
        "Files in mm with the SIMPACK header honoured; see wr_profile.h for the conventions.\n"
        "Names of files and of the plot must not hold control characters (newline, tab ..).\n"
        "Output: CSV on stdout (lengths mm, angles rad), its columns named as the fields of\n"
        "wrGeometryRow (wr_geometry.h) with their unit: y_mm, z_mm, roll_mrad, dr_mm,\n"
        "rollingRadiusL_mm, rollingRadiusR_mm, contactAngleL_rad, contactAngleR_rad,\n"
        "trackYL_mm, trackYR_mm, wheelSL_mm, wheelSR_mm, railUL_mm, railUR_mm, nL, nR, flangeL,\n"
        "flangeR; then '# name value unit' lines: flange_contact_shift is 'none -' when no\n"
        "flange contact occurs within --ymax-mm; dr_at_amplitude is interpolated linearly in\n"
        "the table; warnings lists the warnings the contact searches of the sweep and the\n"
        "profiles (WR_WARN_RAIL_TILTED, once) raised, as\n"
        "NAME=count[,NAME=count..] (wr_common.h), or 'none'.  Everything, the plot included,\n"
        "is computed before anything is printed: a failure prints only its error.  When the\n"
        "centred wheelset (y = 0) finds no contact equilibrium, touches both rails with its\n"
        "flanges (jammed), or touches nearer than --ymax-mm to the wheel's field-side edge,\n"
        "the profiles, --gauge-mm and --flange-back-mm do not fit each other (exit 2); a\n"
        "failure at another shift is a failure of the computation (exit 1), e.g. a shift\n"
        "where a flange wedges the wheelset on one wheel, the other above its rail.\n");
}

/* Parses the options into o; returns -1 to go on, else the exit code. */
static int parse(int argc, char **argv, options *o) {
    *o = (options){"s1002", "60e1", NULL, 1435, 1360, 40, 460, 3, 10, 0.05,
                   0.02,    0.1,    0,    0,    0,    0,  0,   0, 0,  0};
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
        case O_WHEEL_MIRROR_Y:
            o->wheelMirrorY = 1;
            break;
        case O_WHEEL_MIRROR_Z:
            o->wheelMirrorZ = 1;
            break;
        case O_RAIL_MIRROR_Y:
            o->railMirrorY = 1;
            break;
        case O_RAIL_MIRROR_Z:
            o->railMirrorZ = 1;
            break;
        case O_RAIL_CANT:
            ok = cliParseNumber(&p, k, v, 0, 1e6, CLI_CLOSED, &o->railCant);
            if (ok && o->railCant != 0 && o->railCant < 10)
                ok = !cliUsageError(&p,
                                    "--rail-cant %s is out of range, expected 0 (none) or "
                                    "[10, 1e+06] (1:10 is 0.0997 rad, the library's 0.1 rad)",
                                    v);
            o->railCantGiven = 1;
            break;
        }
    }
    if (!ok || cliRequires(&p, O_FORCE, O_PLOT, "it replaces an existing plot file"))
        return CLI_EXIT_USAGE;
    /* the readers' options apply to files only, not to the analytic profiles */
    static const int fileOption[5] = {O_WHEEL_MIRROR_Y, O_WHEEL_MIRROR_Z, O_RAIL_MIRROR_Y,
                                      O_RAIL_MIRROR_Z, O_RAIL_CANT};
    for (int i = 0; i < 5; i++) {
        int wheelOpt = i < 2;
        const char *name = wheelOpt ? o->wheel : o->rail;
        if (cliGiven(&p, fileOption[i]) && !strcmp(name, wheelOpt ? "s1002" : "60e1"))
            return cliUsageError(&p, "--%s applies to a profile file, not to the analytic --%s %s",
                                 kOptions[fileOption[i]].name, wheelOpt ? "wheel" : "rail", name);
    }
    /* names go into the output lines and, with --plot, into gnuplot's script: no control
     * characters (a newline would end a line of either) */
    const char *names[3] = {o->wheel, o->rail, o->plot};
    const int nameOption[3] = {O_WHEEL, O_RAIL, O_PLOT};
    for (int i = 0; i < 3; i++) {
        int bad = cliControlCharacter(names[i]);
        if (bad >= 0)
            return cliUsageError(&p,
                                 "--%s: the name holds the control character 0x%02x, which "
                                 "the output cannot show",
                                 kOptions[nameOption[i]].name, (unsigned)bad);
    }
    struct stat st;
    if (o->plot && lstat(o->plot, &st) == 0 && (!o->force || !S_ISREG(st.st_mode)))
        return cliUsageError(&p, "--plot %s exists: %s", o->plot,
                             S_ISREG(st.st_mode) ? "give a new name, or --force to replace it"
                                                 : "it is not a file");
    if (o->plot && !cliOnPath("gnuplot"))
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
     * the conicity's motion spans 2 amplitude (about its equilibrium), within the table */
    double yEnd = floor(o->ymax / o->step + 1e-9) * o->step;
    if (o->amplitude >= yEnd)
        return cliUsageError(&p,
                             "--amplitude-mm %g is not below the table's last shift %g mm "
                             "(--ymax-mm %g in whole --step-mm %g)",
                             o->amplitude, yEnd, o->ymax, o->step);
    return -1;
}

/* The wheel or rail of the options; NULL with the message printed. */
static wrProfile *profile(const options *o, wrProfileKind kind) {
    int isWheel = kind == WR_PROFILE_WHEEL;
    const char *name = isWheel ? o->wheel : o->rail;
    wrProfile *p = NULL;
    char err[WR_ERR_MAX] = "";
    wrStatus st;
    if (isWheel && !strcmp(name, "s1002"))
        st = wrProfileCreateS1002(&p, err, sizeof err);
    else if (!isWheel && !strcmp(name, "60e1"))
        st = wrProfileCreate60E1(&p, err, sizeof err);
    else {
        wrProfileFileDef d = wrDefaultProfileFileDef();
        d.kind = kind;
        d.mirrorY = isWheel ? o->wheelMirrorY : o->railMirrorY;
        d.mirrorZ = isWheel ? o->wheelMirrorZ : o->railMirrorZ;
        if (!isWheel && o->railCant > 0) d.railCant = atan(1.0 / o->railCant);
        st = wrProfileLoad(name, &d, &p, err, sizeof err);
    }
    if (st != WR_OK)
        fprintf(stderr, "conicity: --%s %s: %s\n", isWheel ? "wheel" : "rail", name, err);
    return p;
}

/* s as a gnuplot single-quoted string: in one, a quote is written '' and nothing else is
 * special (no backslash escapes; no backquote or macro substitution inside single quotes).
 * Control characters are refused with the options (cliControlCharacter). */
static void gnuplotString(FILE *g, const char *s) {
    fputc('\'', g);
    for (; *s; s++) {
        if (*s == '\'') fputc('\'', g);
        fputc(*s, g);
    }
    fputc('\'', g);
}

/* Starts gnuplot reading its script from fd; returns its pid (registered with
 * cliCleanupChild, so that a signal ends it before the partial files go), -1 on failure. */
static pid_t startGnuplot(int fd) {
    cliSignalsHold(1);
    pid_t pid = fork();
    if (pid == 0) { /* the child: our signal handling is not gnuplot's */
        cliCleanupForget();
        cliSignalsHold(0);
        if (dup2(fd, STDIN_FILENO) < 0) _exit(127);
        close(fd);
        execlp("gnuplot", "gnuplot", (char *)NULL);
        _exit(127);
    }
    if (pid > 0) cliCleanupChild(pid);
    cliSignalsHold(0);
    return pid;
}

/* Plots dr(y) and the contact positions of the table into o->plot: the data into
 * $TMPDIR/conicity_XXXXXX, gnuplot writing PLOT.PID.partial, renamed to PLOT when gnuplot
 * succeeded.  SIGINT, SIGTERM and SIGHUP meanwhile end gnuplot, remove both files and end
 * the program by the signal (cli.h).  1 on success; else 0 with the message printed and
 * nothing left behind. */
static int plotTable(const options *o, const wrGeometryRow *rows, size_t n, const char *wheel,
                     const char *rail, double lambda) {
    char tmp[CLI_CLEANUP_PATH], dat[CLI_CLEANUP_PATH], msg[CLI_CLEANUP_PATH + 80];
    const char *dir = getenv("TMPDIR");
    if (!dir || !*dir || cliControlCharacter(dir) >= 0) dir = "/tmp";
    if (snprintf(tmp, sizeof tmp, "%s.%ld.partial", o->plot, (long)getpid()) >= (int)sizeof tmp ||
        snprintf(dat, sizeof dat, "%s/conicity_XXXXXX", dir) >= (int)sizeof dat) {
        fprintf(stderr, "conicity: --plot %s: the file name is too long\n", o->plot);
        return 0;
    }
    snprintf(msg, sizeof msg, "\nconicity: interrupted: removed the unfinished %s\n", tmp);
    cliCleanupMessage(msg);
    cliSignalsHold(1);
    int fd = mkstemp(dat);
    int ok = fd >= 0 && cliCleanupAdd("conicity", dat, 0) && cliCleanupAdd("conicity", tmp, 0);
    cliSignalsHold(0);
    if (fd < 0)
        fprintf(stderr, "conicity: --plot %s: cannot create %s: %s\n", o->plot, dat,
                strerror(errno));
    FILE *f = ok ? fdopen(fd, "w") : NULL;
    if (f) {
        for (size_t i = 0; i < n; i++)
            fprintf(f, "%g %g %g %g\n", rows[i].y * 1e3, rows[i].dr * 1e3, rows[i].wheelSL * 1e3,
                    rows[i].wheelSR * 1e3);
        ok = !ferror(f);
        ok = fclose(f) == 0 && ok;
        if (!ok) fprintf(stderr, "conicity: --plot %s: writing %s failed\n", o->plot, dat);
    } else if (fd >= 0)
        close(fd);
    int pipeFd[2] = {-1, -1};
    pid_t pid = -1;
    if (ok && pipe(pipeFd) == 0) {
        fcntl(pipeFd[1], F_SETFD, FD_CLOEXEC); /* gnuplot must not hold its own input open */
        pid = startGnuplot(pipeFd[0]);
        close(pipeFd[0]);
    }
    FILE *g = pid > 0 ? fdopen(pipeFd[1], "w") : NULL;
    if (!g && pipeFd[1] >= 0) close(pipeFd[1]);
    int plotted = 0;
    if (g) {
        /* a gnuplot that ends early must not end us by SIGPIPE: its exit status tells */
        struct sigaction ignore, before;
        memset(&ignore, 0, sizeof ignore);
        ignore.sa_handler = SIG_IGN;
        sigaction(SIGPIPE, &ignore, &before);
        char title[1024];
        snprintf(title, sizeof title, "%s on %s: equivalent conicity %.3f at %.1f mm", wheel, rail,
                 lambda, o->amplitude);
        fprintf(g, "set terminal pngcairo size 900,700\nset output ");
        gnuplotString(g, tmp);
        fprintf(g, "\nset multiplot layout 2,1\nset grid\nset xlabel 'lateral shift y [mm]'\n"
                   "set ylabel 'dr [mm]'\nset title ");
        gnuplotString(g, title);
        fprintf(g, "\nplot ");
        gnuplotString(g, dat);
        fprintf(g, " u 1:2 w l t 'dr = rollingRadiusL - rollingRadiusR'\n"
                   "set ylabel 'wheel profile coordinate wheelS [mm]'\nset title ''\nplot ");
        gnuplotString(g, dat);
        fprintf(g, " u 1:3 w l t 'left wheel', '' u 1:4 w l t 'right wheel'\nunset multiplot\n");
        int wrote = !ferror(g);
        wrote = fclose(g) == 0 && wrote;
        int status = 0;
        int reaped = cliReapChild(pid, &status);
        sigaction(SIGPIPE, &before, NULL);
        plotted = wrote && reaped && WIFEXITED(status) && WEXITSTATUS(status) == 0;
    } else if (pid > 0) {
        int status;
        kill(pid, SIGTERM); /* not yet reaped: the pid is still gnuplot's */
        cliReapChild(pid, &status);
    }
    if (ok) unlink(dat);
    cliSignalsHold(1);
    plotted = plotted && rename(tmp, o->plot) == 0;
    if (plotted)
        cliCleanupForget();
    else
        cliCleanupNow();
    cliSignalsHold(0);
    if (ok && !plotted)
        fprintf(stderr, "conicity: --plot %s: gnuplot did not write the plot\n", o->plot);
    return plotted;
}

int main(int argc, char **argv) {
    /* options */
    options o;
    int rc = parse(argc, argv, &o);
    if (rc >= 0) return rc;
    rc = CLI_EXIT_OK;

    /* set-up */
    wrProfile *wheel = profile(&o, WR_PROFILE_WHEEL), *rail = profile(&o, WR_PROFILE_RAIL);
    unsigned railWarnings = rail ? wrProfileGetWarnings(rail) : 0;
    if (rail && (railWarnings & (1u << WR_WARN_RAIL_TILTED)) && !o.railCantGiven) {
        double tilt = wrProfileRailTilt(rail);
        fprintf(stderr,
                "conicity: --rail %s: the rail's head is tilted by %.4f rad (about 1:%.0f): the "
                "file looks already canted, and --inclination would cant it again; give "
                "--rail-cant N to turn it back from 1:N first, or --rail-cant 0 to use it as it "
                "is\n",
                o.rail, tilt, fabs(1.0 / tan(tilt)));
        wrProfileDestroy(wheel);
        wrProfileDestroy(rail);
        return CLI_EXIT_USAGE;
    }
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
    /* the centred wheelset first: without an equilibrium there, the profiles, the gauge and
     * the flange-back spacing do not fit each other (bad input); elsewhere in the sweep, a
     * failure is one of the computation */
    long warnedBefore[WR_WARN_COUNT];
    wrWheelsetPose centred = {0.0, 0.0, 0.0, 0.0};
    if (wrWheelsetEquilibrium(ws, &centred, NULL, NULL, err, sizeof err) != WR_OK) {
        fprintf(stderr,
                "conicity: --wheel %s, --rail %s, --gauge-mm %g and --flange-back-mm %g do not "
                "fit each other: the centred wheelset (y = 0) has no contact equilibrium: %s "
                "(see conicity --help)\n",
                o.wheel, o.rail, o.gauge, o.flangeBack, err);
        rc = CLI_EXIT_USAGE;
        goto shutdown;
    }
    /* and it must stand on its treads: with a flange contact on both wheels at y = 0 the
     * flanges jam the wheelset (its flange-face distance exceeds the gauge: at 1435 mm with
     * S1002, a flange-back spacing above 1370 mm), and a contact nearer to the wheel's
     * field-side edge than ymax runs off the wheel within the sweep (too narrow a
     * wheelset: the wheels ride on their edge) */
    wrContactSet cl, cr0;
    if (wrWheelsetContact(ws, &centred, &cl, &cr0, err, sizeof err) != WR_OK) {
        fprintf(stderr, "conicity: the centred wheelset's contact: %s\n", err);
        rc = CLI_EXIT_FAILED;
        goto shutdown;
    }
    double sLo, sHi;
    wrProfileGetRange(wheel, &sLo, &sHi);
    int flanges = 0;
    double sOut = -INFINITY;
    for (int k = 0; k < 2; k++) {
        const wrContactSet *c = k == 0 ? &cl : &cr0;
        int fl = 0;
        for (int j = 0; j < c->n; j++) {
            if (c->pt[j].contactAngle >= def.flangeAngle) fl = 1;
            if (c->pt[j].wheelS > sOut) sOut = c->pt[j].wheelS;
        }
        flanges += fl;
    }
    if (flanges == 2) {
        fprintf(stderr,
                "conicity: --wheel %s, --rail %s, --gauge-mm %g and --flange-back-mm %g do not "
                "fit each other: the centred wheelset (y = 0) touches both rails with its "
                "flanges, jammed %.3f mm up (the flange-face distance exceeds the gauge; "
                "see conicity --help)\n",
                o.wheel, o.rail, o.gauge, o.flangeBack, centred.z * 1e3);
        rc = CLI_EXIT_USAGE;
        goto shutdown;
    }
    if (sOut > sHi - o.ymax * 1e-3) {
        fprintf(stderr,
                "conicity: --wheel %s, --rail %s, --gauge-mm %g and --flange-back-mm %g do not "
                "fit each other: the centred wheelset (y = 0) touches its rails %.2f mm from "
                "the wheel's field-side edge, less than --ymax-mm %g: the contact would run "
                "off the wheel within the sweep (see conicity --help)\n",
                o.wheel, o.rail, o.gauge, o.flangeBack, (sHi - sOut) * 1e3, o.ymax);
        rc = CLI_EXIT_USAGE;
        goto shutdown;
    }
    for (int w = 0; w < WR_WARN_COUNT; w++)
        warnedBefore[w] = wrWheelsetWarningCount(ws, (wrWarning)w);
    double t0 = cliNow();
    if (wrWheelsetGeometryFunctions(ws, y + half, half + 1, rows + half, err, sizeof err) !=
            WR_OK ||
        wrWheelsetGeometryFunctions(ws, yneg, half + 1, rneg, err, sizeof err) != WR_OK) {
        fprintf(stderr, "conicity: contact geometry over the shifts up to --ymax-mm %g: %s\n",
                o.ymax, err);
        rc = CLI_EXIT_FAILED;
        goto shutdown;
    }
    for (size_t k = 1; k <= half; k++)
        rows[half - k] = rneg[k];
    double tSweep = cliNow() - t0;
    for (size_t i = 0; i < n; i++)
        dr[i] = rows[i].dr;

    /* the equivalent conicity before any output: a failure prints only its error */
    wrConicityResult cr = {NAN, NAN, NAN, NAN, NAN, NAN};
    st = wrEquivalentConicityCentred(y, dr, n, o.amplitude * 1e-3, def.wheelRadius,
                                     wrWheelsetHalfTapingDistance(ws), &cr, err, sizeof err);
    double lambda = cr.conicity, L = cr.wavelength;
    if (st != WR_OK) {
        fprintf(stderr, "conicity: equivalent conicity at --amplitude-mm %g: %s\n", o.amplitude,
                err);
        rc = CLI_EXIT_FAILED;
        goto shutdown;
    }

    /* the warnings of the sweep's contact searches (not of the check at y = 0 before it) */
    long warned[WR_WARN_COUNT];
    for (int w = 0; w < WR_WARN_COUNT; w++)
        warned[w] = wrWheelsetWarningCount(ws, (wrWarning)w) - warnedBefore[w] +
                    ((railWarnings >> w) & 1u) + ((wrProfileGetWarnings(wheel) >> w) & 1u);

    /* the plot, also before any output */
    int plotted = 0;
    if (o.plot) {
        plotted = plotTable(&o, rows, n, wrProfileGetName(wheel), wrProfileGetName(rail), lambda);
        if (!plotted) {
            rc = CLI_EXIT_FAILED;
            goto shutdown;
        }
    }

    /* output: CSV, its columns named as wrGeometryRow's fields */
    printf("y_mm,z_mm,roll_mrad,dr_mm,rollingRadiusL_mm,rollingRadiusR_mm,contactAngleL_rad,"
           "contactAngleR_rad,trackYL_mm,trackYR_mm,wheelSL_mm,wheelSR_mm,railUL_mm,railUR_mm,"
           "nL,nR,flangeL,flangeR\n");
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
    /* the centring of the conicity's motion (wr_geometry.h): about dr(y0) = 0, between two
       turning points 2 amplitude apart */
    printf(
        "# conicity_equilibrium %.4f mm\n# conicity_y_minus %.4f mm\n# conicity_y_plus %.4f mm\n",
        cr.equilibrium * 1e3, cr.yMinus * 1e3, cr.yPlus * 1e3);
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
    printf("# warnings ");
    int anyWarning = 0;
    for (int w = 0; w < WR_WARN_COUNT; w++)
        if (warned[w] > 0)
            printf("%s%s=%ld", anyWarning++ ? "," : "", wrWarningName((wrWarning)w), warned[w]);
    printf("%s -\n", anyWarning ? "" : "none");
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

    if (plotted) printf("# plot %s -\n", o.plot);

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
