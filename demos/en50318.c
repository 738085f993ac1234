/* en50318.c - the EN 50318:2002 reference case: the two-mass pantograph running under the
 * reference catenary, its contact force evaluated as the standard asks and set beside the
 * standard's acceptance ranges.
 *
 * What it runs: the catenary of ancfDefaultCatenaryDef() (10 spans of 60 m, en50318.md) with
 * extra spans at both ends, the pantograph of roDefaultPantographDef() on a carrier starting
 * at the first support of the 10 spans and running to their last support, integrated by the
 * stepper of railode.h (ODE sub-steps inside each catenary macro step), at 250 and 300 km/h
 * (--speed-kmh chooses).  The contact force is filtered and its statistics taken over the
 * analysis section, the two middle spans (spans 5 and 6 of 10; with --spans N the middle two
 * of N), by roContactStatistics (ro_stats.h): mean Fm, sigma, Fm +/- 3 sigma, actual extremes,
 * loss of contact, and the largest uplift of the contact wire at a support of the section.
 * Each output is printed beside its range of en50318.md with pass or fail, then a summary.
 * The ranges belong to 250 and 300 km/h only: at another speed the outputs are printed alone.
 *
 * Output folder (--out, default out/en50318-YYYYmmdd-HHMMSS, a new one per run):
 *   parameters.json      every resolved parameter of the run and the library version
 *   force_<V>kmh.csv     per speed V, one row per macro step: time, head position (from the
 *                        first support of the spans, the frame of the section), raw and
 *                        filtered contact force, head displacement from its static height,
 *                        uplift of the contact wire at the three supports of the section
 *   statistics.csv       the statistics of every speed with their ranges and pass/fail
 *   plot_<V>kmh.png      per speed, when gnuplot is on PATH: force, head and supports
 * Written into OUT.PID.partial, renamed to OUT when complete; an existing OUT stops the run
 * unless --force (which replaces it after the run, when it holds only en50318's files);
 * SIGINT, SIGTERM and SIGHUP remove the partial folder and end the program by the signal.
 *
 * Sections: options, output folder, model, one speed's run, report, main.  Exit status: 0
 * the report was written (whether its cells pass or not: it is a report), 1 a failure of the
 * model or of writing, 2 bad options (cli.h). */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "cli.h"
#include "railode.h"
#include "ro_stats.h"

/* --- options --------------------------------------------------------------------------- */

#define MAX_SPEEDS 8

typedef struct Options {
    double speedKmh[MAX_SPEEDS];
    int speedCount;
    int contactMode; /* roContactMode */
    double macroStep;
    int subSteps;
    double elementLength;
    int spans, extraSpans;
    double steadyArmStiffness, steadyArmMass;
    int dropperSet;       /* 0 standard, 1 alternative */
    int ends;             /* ancfCatenaryEnds */
    int messengerSupport; /* ancfCatenarySupport */
    double alpha, beta;
    double upliftForce, contactStiffness, contactDamping;
    int filterOrder;
    double cutoffHz;
    int scheme;     /* 0 reference, 1 fast */
    int prediction; /* roWirePrediction */
    int geometry;   /* roContactGeometry */
    double stagger, workingWidth;
    const char *out;
    int force, timing, progress;
} Options;

enum {
    O_SPEED,
    O_CONTACT_MODE,
    O_MACRO_STEP,
    O_SUB_STEPS,
    O_ELEMENT_LENGTH,
    O_SPANS,
    O_EXTRA_SPANS,
    O_STEADY_ARM_STIFFNESS,
    O_STEADY_ARM_MASS,
    O_DROPPER_SET,
    O_WIRE_ENDS,
    O_MESSENGER_SUPPORT,
    O_RAYLEIGH_ALPHA,
    O_RAYLEIGH_BETA,
    O_UPLIFT_FORCE,
    O_CONTACT_STIFFNESS,
    O_CONTACT_DAMPING,
    O_FILTER_ORDER,
    O_CUTOFF,
    O_SCHEME,
    O_PREDICTION,
    O_GEOMETRY,
    O_STAGGER,
    O_WORKING_WIDTH,
    O_OUT,
    O_FORCE,
    O_TIMING,
    O_PROGRESS,
    O_COUNT
};
static const cliOption kOptions[O_COUNT] = {{"speed-kmh", 1},
                                            {"contact-mode", 1},
                                            {"macro-step", 1},
                                            {"sub-steps", 1},
                                            {"element-length", 1},
                                            {"spans", 1},
                                            {"extra-spans", 1},
                                            {"steady-arm-stiffness", 1},
                                            {"steady-arm-mass", 1},
                                            {"dropper-set", 1},
                                            {"wire-ends", 1},
                                            {"messenger-support", 1},
                                            {"rayleigh-alpha", 1},
                                            {"rayleigh-beta", 1},
                                            {"uplift-force", 1},
                                            {"contact-stiffness", 1},
                                            {"contact-damping", 1},
                                            {"filter-order", 1},
                                            {"cutoff-hz", 1},
                                            {"scheme", 1},
                                            {"prediction", 1},
                                            {"contact-geometry", 1},
                                            {"stagger", 1},
                                            {"working-width", 1},
                                            {"out", 1},
                                            {"force", 0},
                                            {"timing", 0},
                                            {"progress", 0}};
static const char *const kContactModes[] = {"penalty", "joint", "bilateral"};
static const char *const kSchemes[] = {"reference", "fast"};
static const char *const kPredictions[] = {"extrapolate", "hold"};
static const char *const kGeometries[] = {"strip", "planar"}; /* roContactGeometry order */
static const char *const kDropperSets[] = {"standard", "alternative"};
static const char *const kWireEnds[] = {"weight", "fixed"};          /* ancfCatenaryEnds order */
static const char *const kMessengerSupports[] = {"fixed", "spring"}; /* ancfCatenarySupport */

/* The alternative dropper positions of en50318.md [choice]: a set seen in secondary sources
 * (the standard set, 4.5 m from each support and equally spaced between, is the default of
 * ancfDefaultCatenaryDef). */
static const double kAlternativeDroppers[9] = {5.0, 10.5, 17.0, 23.5, 30.0, 36.5, 43.0, 49.5, 55.0};

/* Extra spans at each end [choice].  The wave a pantograph starts in the contact wire runs
 * backward at c = sqrt(T / rhoA) = 121.7 m/s, is reflected at the line's left end, a distance
 * e behind the start, and runs after the head (speed v): it catches the head at
 * t = 2 e / (c - v).  It must come after the head has left the analysis section, 360 m after
 * the start (t = 360 / v): e > 180 (c - v) / v = 136 m at 250 km/h, 83 m at 300 km/h.  Three
 * spans, 180 m, keep both speeds clear.  (The wave ahead of the head meets it after its
 * reflection at the right end, R ahead of the start, at t = 2 R / (c + v): R = 600 m without
 * extra spans already clears 495 m at 250 km/h.)  The report prints when the reflection
 * arrives. */
#define EN_EXTRA_SPANS RO_EN50318_EXTRA_SPANS

/* Ranges of the options.  Element length: catenary.c's limit (form finding fails below it on
 * round-off); speed: the pantograph's carrier speed [0, 250] m/s; macro step: catenary.c's. */
#define EN_MIN_ELEMENT_LENGTH 0.01
#define EN_MAX_SPANS 1000        /* spans + 2 extra spans (ancfCatenaryDef.spanCount) */
#define EN_MAX_ELEMENTS 1e6      /* per wire, as catenary.c */
#define EN_MAX_STEPS 2000000     /* macro steps per speed: 7 recorded doubles each, 112 MB */
#define EN_STATS_MIN_RATIO 200.0 /* roStatsDef.cutoff >= sampleRate / 200 (ro_stats.h) */

static void usage(FILE *f) {
    ancfCatenaryDef cd = ancfDefaultCatenaryDef();
    roPantographDef pd = roDefaultPantographDef();
    roStepperDef sd = roDefaultStepperDef();
    roStatsDef td = roDefaultStatsDef();
    fprintf(f,
            "usage: en50318 [options]\n"
            "Runs the EN 50318:2002 reference case (two-mass pantograph under the reference\n"
            "catenary) and prints the contact-force statistics of the analysis section (spans\n"
            "5 and 6 of 10) beside the standard's acceptance ranges, with pass/fail per cell.\n"
            "  --speed-kmh LIST          speeds [km/h], each (0, 900], up to %d separated by\n"
            "                            commas (default 250,300: the standard's two speeds;\n"
            "                            the ranges exist for these two only)\n"
            "  --contact-mode MODE       penalty (default, the standard's), joint (an ODE\n"
            "                            contact joint) or bilateral (never loses contact)\n"
            "  --contact-stiffness N/M   contact stiffness [N/m], (0, 1e9] (default %g)\n"
            "  --contact-damping NS/M    contact damping [N s/m], [0, 1e6] (default %g)\n"
            "  --uplift-force N          static uplift force [N], [0, 10000] (default %g)\n"
            "  --macro-step S            catenary step [s], [1e-05, 0.01] (default %g); the\n"
            "                            filter's cut-off must be at least (1/S)/200\n"
            "  --sub-steps N             ODE steps per macro step, 1..10000 (default %d)\n"
            "  --scheme SCHEME           catenary integrator: fast (default, modified Newton)\n"
            "                            or reference (full Newton)\n"
            "  --prediction P            the wire the head sees within a macro step:\n"
            "                            extrapolate (default) or hold\n"
            "  --contact-geometry G      strip (default: the wire against the collector\n"
            "                            strip with libccd, gives the lateral position) or\n"
            "                            planar (the bare EN 50318 law); equal on the\n"
            "                            strip's working surface\n"
            "  --stagger M               the contact wire's zig-zag at the supports [m],\n"
            "                            [0, 1] (default %g); geometry only, the wires'\n"
            "                            dynamics stay planar\n"
            "  --working-width M         the strip's flat working width [m], [0.01, 1.59]\n"
            "                            (default %g); beyond it the horns\n",
            MAX_SPEEDS, pd.contact.stiffness, pd.contact.damping, pd.upliftForce, sd.catenary.h,
            sd.subSteps, cd.stagger, pd.strip.workingWidth);
    fprintf(f,
            "  --element-length M        target element length [m], [0.01, 10] (default %g),\n"
            "                            at most 1e6 elements per wire\n"
            "  --spans N                 spans of the line, even, 2..1000 (default %d); the\n"
            "                            analysis section is always the middle two spans\n"
            "  --extra-spans N           further spans at each end, 0..100 (default %d); the\n"
            "                            wave reflected at the line's left end, e behind the\n"
            "                            start, catches the head at t = 2e/(c - v), c = 121.7\n"
            "                            m/s: it must come after the head left the section,\n"
            "                            e > 136 m at 250 km/h, 83 m at 300 km/h; 3 spans are\n"
            "                            180 m.  spans + 2 extra-spans at most 1000\n"
            "  --dropper-set SET         standard (default: 4.5 m from each support, equally\n"
            "                            spaced between) or alternative (5, 10.5, 17, .. 55 m)\n"
            "  --wire-ends ENDS          weight (default: left ends anchored, right ends held\n"
            "                            by a constant force) or fixed (both anchored, the\n"
            "                            tension held by pre-strain)\n"
            "  --messenger-support S     fixed (default) or spring: the messenger wire on a\n"
            "                            vertical spring of %g N/m at each support (both\n"
            "                            in en50318.md)\n"
            "  --steady-arm-stiffness N/M  vertical steady-arm stiffness [N/m], [0, 1e10]\n"
            "                            (default %g)\n"
            "  --steady-arm-mass KG      mass at a steady arm [kg], [0, 100] (default %g)\n"
            "  --rayleigh-alpha 1/S      Rayleigh damping of both wires, mass part [1/s],\n"
            "                            [0, 1000] (default %g)\n"
            "  --rayleigh-beta S         stiffness part [s], [0, 1] (default %g)\n"
            "  --filter-order N          Butterworth order of one pass, 1..10 (default %d);\n"
            "                            applied forward and backward (zero phase)\n"
            "  --cutoff-hz HZ            filter cut-off [Hz], (0, 1000] and below half the\n"
            "                            sample rate 1/macro-step (default %g)\n"
            "  --out DIR                 output folder, must not exist (default: a new\n"
            "                            out/en50318-YYYYmmdd-HHMMSS); parents are created\n"
            "  --force                   with --out: replace an existing DIR at the end of a\n"
            "                            complete run, if it holds only en50318's files\n"
            "  --timing                  also print wall times and the real-time factor\n"
            "  --progress                progress on stderr (the default when it is a terminal)\n"
            "  -h, --help                this text\n",
            cd.elementLength, cd.spanCount, EN_EXTRA_SPANS, cd.messengerSupportStiffness,
            cd.steadyArmStiffness, cd.steadyArmMass, cd.contactWire.alpha, cd.contactWire.beta,
            td.order, td.cutoff);
    fprintf(f,
            "Files: parameters.json, force_<V>kmh.csv per speed V (time, head x from the first\n"
            "support of the spans, raw and filtered force, head displacement, uplift at the\n"
            "supports of the section), statistics.csv, and plot_<V>kmh.png when gnuplot is on\n"
            "PATH.  They are written into DIR.PID.partial, renamed to DIR when the run is\n"
            "complete; SIGINT/SIGTERM/SIGHUP remove it, leave DIR as it was and end the program\n"
            "by that signal.  A line 'warnings: none' (or 'NAME x COUNT, ..') per speed counts\n"
            "the macro steps that raised each warning (railode.h).  The exit status is 0 when\n"
            "the report was written, whether its cells pass or fail.\n");
}

/* The comma-separated speeds of --speed-kmh; 1 on success. */
static int parseSpeeds(const cliParser *p, const char *text, Options *o) {
    o->speedCount = 0;
    char buf[256];
    if (snprintf(buf, sizeof buf, "%s", text) >= (int)sizeof buf) {
        cliUsageError(p, "--speed-kmh: the list is too long");
        return 0;
    }
    char *save = NULL;
    int commas = 0;
    for (const char *c = buf; *c; c++)
        commas += *c == ',';
    for (char *t = strtok_r(buf, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
        if (o->speedCount == MAX_SPEEDS) {
            cliUsageError(p, "--speed-kmh '%s': more than %d speeds", text, MAX_SPEEDS);
            return 0;
        }
        double v;
        if (!cliParseNumber(p, O_SPEED, t, 0.0, 900.0, CLI_OPEN_LO, &v)) return 0;
        for (int i = 0; i < o->speedCount; i++)
            if (o->speedKmh[i] == v) {
                cliUsageError(p, "--speed-kmh '%s' lists %g twice", text, v);
                return 0;
            }
        o->speedKmh[o->speedCount++] = v;
    }
    if (o->speedCount != commas + 1) { /* ",250", "250,,300", "250," */
        cliUsageError(p, "--speed-kmh '%s': expected speeds separated by single commas", text);
        return 0;
    }
    return 1;
}

/* Returns -1 to run, else the exit code (after --help or a bad option). */
static int parseOptions(int argc, char **argv, Options *o) {
    ancfCatenaryDef cd = ancfDefaultCatenaryDef();
    roPantographDef pd = roDefaultPantographDef();
    roStepperDef sd = roDefaultStepperDef();
    roStatsDef td = roDefaultStatsDef();
    memset(o, 0, sizeof *o);
    o->speedKmh[0] = 250.0; /* the standard's two speeds [2] */
    o->speedKmh[1] = 300.0;
    o->speedCount = 2;
    o->contactMode = (int)pd.contact.mode;
    o->macroStep = sd.catenary.h;
    o->subSteps = sd.subSteps;
    o->elementLength = cd.elementLength;
    o->spans = cd.spanCount;
    o->extraSpans = EN_EXTRA_SPANS;
    o->steadyArmStiffness = cd.steadyArmStiffness;
    o->steadyArmMass = cd.steadyArmMass;
    o->ends = (int)cd.ends;
    o->messengerSupport = (int)cd.messengerSupport;
    o->alpha = cd.contactWire.alpha;
    o->beta = cd.contactWire.beta;
    o->upliftForce = pd.upliftForce;
    o->contactStiffness = pd.contact.stiffness;
    o->contactDamping = pd.contact.damping;
    o->filterOrder = td.order;
    o->cutoffHz = td.cutoff;
    o->scheme = sd.catenary.scheme == ANCF_SCHEME_NEWTON ? 0 : 1;
    o->prediction = (int)sd.prediction;
    o->geometry = (int)pd.contact.geometry;
    o->stagger = cd.stagger;
    o->workingWidth = pd.strip.workingWidth;
    cliParser p;
    cliParserInit(&p, "en50318", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    int ok = 1;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k); /* after --help, or a bad option */
        switch (k) {
        case O_SPEED:
            ok = parseSpeeds(&p, v, o);
            break;
        case O_CONTACT_MODE:
            ok = cliParseChoice(&p, k, v, kContactModes, 3, &o->contactMode);
            break;
        case O_MACRO_STEP:
            ok = cliParseNumber(&p, k, v, 1e-5, 0.01, CLI_CLOSED, &o->macroStep);
            break;
        case O_SUB_STEPS:
            ok = cliParseInt(&p, k, v, 1, 10000, &o->subSteps);
            break;
        case O_ELEMENT_LENGTH:
            ok = cliParseNumber(&p, k, v, EN_MIN_ELEMENT_LENGTH, 10, CLI_CLOSED, &o->elementLength);
            break;
        case O_SPANS:
            ok = cliParseInt(&p, k, v, 2, EN_MAX_SPANS, &o->spans);
            if (ok && o->spans % 2)
                ok = !cliUsageError(&p,
                                    "--spans %d is odd: the analysis section is the middle two "
                                    "spans, expected an even number",
                                    o->spans);
            break;
        case O_EXTRA_SPANS:
            ok = cliParseInt(&p, k, v, 0, 100, &o->extraSpans);
            break;
        case O_STEADY_ARM_STIFFNESS:
            ok = cliParseNumber(&p, k, v, 0, 1e10, CLI_CLOSED, &o->steadyArmStiffness);
            break;
        case O_STEADY_ARM_MASS:
            ok = cliParseNumber(&p, k, v, 0, 100, CLI_CLOSED, &o->steadyArmMass);
            break;
        case O_DROPPER_SET:
            ok = cliParseChoice(&p, k, v, kDropperSets, 2, &o->dropperSet);
            break;
        case O_WIRE_ENDS:
            ok = cliParseChoice(&p, k, v, kWireEnds, 2, &o->ends);
            break;
        case O_MESSENGER_SUPPORT:
            ok = cliParseChoice(&p, k, v, kMessengerSupports, 2, &o->messengerSupport);
            break;
        case O_RAYLEIGH_ALPHA:
            ok = cliParseNumber(&p, k, v, 0, 1000, CLI_CLOSED, &o->alpha);
            break;
        case O_RAYLEIGH_BETA:
            ok = cliParseNumber(&p, k, v, 0, 1, CLI_CLOSED, &o->beta);
            break;
        case O_UPLIFT_FORCE:
            ok = cliParseNumber(&p, k, v, 0, 1e4, CLI_CLOSED, &o->upliftForce);
            break;
        case O_CONTACT_STIFFNESS:
            ok = cliParseNumber(&p, k, v, 0, 1e9, CLI_OPEN_LO, &o->contactStiffness);
            break;
        case O_CONTACT_DAMPING:
            ok = cliParseNumber(&p, k, v, 0, 1e6, CLI_CLOSED, &o->contactDamping);
            break;
        case O_FILTER_ORDER:
            ok = cliParseInt(&p, k, v, 1, 10, &o->filterOrder);
            break;
        case O_CUTOFF:
            ok = cliParseNumber(&p, k, v, 0, 1000, CLI_OPEN_LO, &o->cutoffHz);
            break;
        case O_SCHEME:
            ok = cliParseChoice(&p, k, v, kSchemes, 2, &o->scheme);
            break;
        case O_PREDICTION:
            ok = cliParseChoice(&p, k, v, kPredictions, 2, &o->prediction);
            break;
        case O_GEOMETRY:
            ok = cliParseChoice(&p, k, v, kGeometries, 2, &o->geometry);
            break;
        case O_STAGGER:
            ok = cliParseNumber(&p, k, v, 0, 1, CLI_CLOSED, &o->stagger);
            break;
        case O_WORKING_WIDTH:
            ok = cliParseNumber(&p, k, v, 0.01, 1.59, CLI_CLOSED, &o->workingWidth);
            break;
        case O_OUT:
            o->out = v;
            if (cliControlCharacter(v) >= 0)
                ok = !cliUsageError(&p, "--out: the name holds the control character 0x%02x",
                                    cliControlCharacter(v));
            break;
        case O_FORCE:
            o->force = 1;
            break;
        case O_TIMING:
            o->timing = 1;
            break;
        case O_PROGRESS:
            o->progress = 1;
            break;
        }
    }
    if (!ok || cliRequires(&p, O_FORCE, O_OUT, "it replaces an existing --out folder"))
        return CLI_EXIT_USAGE;
    if (o->spans + 2 * o->extraSpans > EN_MAX_SPANS)
        return cliUsageError(&p,
                             "--spans %d and --extra-spans %d: the line has spans + 2 "
                             "extra-spans = %d spans, expected at most %d",
                             o->spans, o->extraSpans, o->spans + 2 * o->extraSpans, EN_MAX_SPANS);
    /* the filter's range (roStatsDef.cutoff, ro_stats.h) at the sample rate 1 / macro step */
    double fs = 1.0 / o->macroStep;
    if (!(o->cutoffHz >= fs / EN_STATS_MIN_RATIO && o->cutoffHz < fs / 2))
        return cliUsageError(&p,
                             "--cutoff-hz %g with --macro-step %g: the filter takes a cut-off in "
                             "[%g, %g) Hz at the sample rate 1/macro-step = %g Hz",
                             o->cutoffHz, o->macroStep, fs / EN_STATS_MIN_RATIO, fs / 2, fs);
    double lineLength = cd.spanLength * (o->spans + 2 * o->extraSpans);
    if (lineLength / o->elementLength > EN_MAX_ELEMENTS)
        return cliUsageError(&p,
                             "--element-length %g over %.1f m (--spans %d, --extra-spans %d): "
                             "%.3g elements per wire, expected at most %g",
                             o->elementLength, lineLength, o->spans, o->extraSpans,
                             lineLength / o->elementLength, EN_MAX_ELEMENTS);
    for (int i = 0; i < o->speedCount; i++) {
        double steps = cd.spanLength * o->spans / (o->speedKmh[i] / 3.6 * o->macroStep);
        if (!(steps >= 2.0 && steps <= EN_MAX_STEPS))
            return cliUsageError(&p,
                                 "--speed-kmh %g --macro-step %g over %.1f m (--spans %d): %.3g "
                                 "macro steps, expected 2 .. %d",
                                 o->speedKmh[i], o->macroStep, cd.spanLength * o->spans, o->spans,
                                 steps, EN_MAX_STEPS);
    }
    return -1;
}

/* --- output folder --------------------------------------------------------------------- */

/* The files of a run: parameters.json, statistics.csv, then per speed force, plot; written
 * into gRun (cli.h: DIR.PID.partial renamed to DIR when complete). */
static cliRunFolder gRun;
enum { F_PARAMS, F_STATS, F_SPEED0 };
#define F_FORCE(i) (F_SPEED0 + 2 * (i))
#define F_PLOT(i) (F_SPEED0 + 2 * (i) + 1)

/* A file name of en50318 (so that --force may replace a folder holding only these). */
static int isRunFileName(const char *n) {
    if (!strcmp(n, "parameters.json") || !strcmp(n, "statistics.csv")) return 1;
    const char *pre[2] = {"force_", "plot_"}, *suf[2] = {"kmh.csv", "kmh.png"};
    size_t len = strlen(n);
    for (int i = 0; i < 2; i++) {
        size_t a = strlen(pre[i]), b = strlen(suf[i]);
        if (len > a + b && !strncmp(n, pre[i], a) && !strcmp(n + len - b, suf[i])) {
            for (size_t k = a; k < len - b; k++)
                if (!(n[k] == '.' || (n[k] >= '0' && n[k] <= '9') || n[k] == 'e' || n[k] == '+'))
                    return 0;
            return 1;
        }
    }
    return 0;
}

/* Names the run's files and prepares the output folder; -1 to go on, else the exit code. */
static int prepareOutput(const Options *o) {
    char names[2 + 2 * MAX_SPEEDS][CLI_RUN_NAME_SIZE];
    const char *ptr[2 + 2 * MAX_SPEEDS];
    int count = F_SPEED0 + 2 * o->speedCount;
    snprintf(names[F_PARAMS], CLI_RUN_NAME_SIZE, "parameters.json");
    snprintf(names[F_STATS], CLI_RUN_NAME_SIZE, "statistics.csv");
    for (int i = 0; i < o->speedCount; i++) {
        snprintf(names[F_FORCE(i)], CLI_RUN_NAME_SIZE, "force_%gkmh.csv", o->speedKmh[i]);
        snprintf(names[F_PLOT(i)], CLI_RUN_NAME_SIZE, "plot_%gkmh.png", o->speedKmh[i]);
    }
    for (int i = 0; i < count; i++)
        ptr[i] = names[i];
    return cliRunFolderPrepare(&gRun, "en50318", o->out, o->force, ptr, count, isRunFileName);
}

/* --- model ----------------------------------------------------------------------------- */

/* The definitions of a run, resolved from the options. */
typedef struct Model {
    ancfCatenaryDef cat;
    roStepperDef stepper;
    roPantographDef panto; /* speed and startX set per run */
    roStatsDef stats;      /* sampleRate, section set from the options and the catenary */
} Model;

static void buildModel(const Options *o, Model *m) {
    m->cat = ancfDefaultCatenaryDef();
    m->cat.spanCount = o->spans;
    m->cat.extraSpans = o->extraSpans;
    m->cat.elementLength = o->elementLength;
    m->cat.steadyArmStiffness = o->steadyArmStiffness;
    m->cat.steadyArmMass = o->steadyArmMass;
    m->cat.ends = (ancfCatenaryEnds)o->ends;
    m->cat.messengerSupport = (ancfCatenarySupport)o->messengerSupport;
    m->cat.stagger = o->stagger;
    m->cat.contactWire.alpha = m->cat.messengerWire.alpha = o->alpha;
    m->cat.contactWire.beta = m->cat.messengerWire.beta = o->beta;
    if (o->dropperSet == 1) {
        m->cat.droppersPerSpan = 9;
        memcpy(m->cat.dropperX, kAlternativeDroppers, sizeof kAlternativeDroppers);
    }
    m->stepper = roDefaultStepperDef();
    m->stepper.catenary.h = o->macroStep;
    m->stepper.catenary.scheme = o->scheme == 0 ? ANCF_SCHEME_NEWTON : ANCF_SCHEME_MODIFIED_NEWTON;
    m->stepper.subSteps = o->subSteps;
    m->stepper.prediction = (roWirePrediction)o->prediction;
    m->panto = roDefaultPantographDef();
    m->panto.upliftForce = o->upliftForce;
    m->panto.contact.mode = (roContactMode)o->contactMode;
    m->panto.contact.stiffness = o->contactStiffness;
    m->panto.contact.damping = o->contactDamping;
    m->panto.contact.geometry = (roContactGeometry)o->geometry;
    m->panto.strip.workingWidth = o->workingWidth;
    m->stats = roDefaultStatsDef();
    m->stats.sampleRate = 1.0 / o->macroStep;
    m->stats.cutoff = o->cutoffHz;
    m->stats.order = o->filterOrder;
}

/* The acceptance ranges of en50318.md [2], per output: Fm, sigma, Fm + 3 sigma, Fm - 3 sigma,
 * actual max, actual min [N], max uplift at a support [m], loss of contact [share]. */
enum { S_MEAN, S_SIGMA, S_STATMAX, S_STATMIN, S_MAX, S_MIN, S_UPLIFT, S_LOSS, S_COUNT };
static const char *const kOutputName[S_COUNT] = {"mean contact force Fm",
                                                 "standard deviation sigma",
                                                 "statistical max Fm+3sigma",
                                                 "statistical min Fm-3sigma",
                                                 "actual max",
                                                 "actual min",
                                                 "max uplift at a support",
                                                 "loss of contact"};
static const char *const kOutputKey[S_COUNT] = {
    "mean",       "sigma",      "stat_max",           "stat_min",
    "actual_max", "actual_min", "max_support_uplift", "loss_of_contact"};
static const char *const kOutputUnit[S_COUNT] = {"N", "N", "N", "N", "N", "N", "m", "1"};
typedef struct Ranges {
    double kmh;
    double lo[S_COUNT], hi[S_COUNT];
} Ranges;
static const Ranges kRanges[2] = {
    {250.0, {110, 26, 190, 20, 175, 50, 0.048, 0}, {120, 31, 210, 40, 210, 75, 0.055, 0}},
    {300.0, {110, 32, 210, -5, 190, 30, 0.055, 0}, {120, 40, 230, 20, 225, 55, 0.065, 0}}};

static const Ranges *rangesOf(double kmh) {
    for (int i = 0; i < 2; i++)
        if (kRanges[i].kmh == kmh) return &kRanges[i];
    return NULL;
}

static void statValues(const roContactStats *s, double v[S_COUNT]) {
    v[S_MEAN] = s->mean;
    v[S_SIGMA] = s->sigma;
    v[S_STATMAX] = s->statMax;
    v[S_STATMIN] = s->statMin;
    v[S_MAX] = s->actualMax;
    v[S_MIN] = s->actualMin;
    v[S_UPLIFT] = s->maxSupportUplift;
    v[S_LOSS] = s->lossShare;
}

/* --- one speed's run ------------------------------------------------------------------- */

#define SECTION_SUPPORTS 3

typedef struct Run {
    double kmh;
    int n; /* samples: the static state at t = 0, then one per macro step */
    double *t, *x, *f, *ff, *dz, *up; /* up: SECTION_SUPPORTS * n, support-major */
    double supportX[SECTION_SUPPORTS];
    int supportIndex[SECTION_SUPPORTS]; /* among the supports of the spans, 0 .. spans */
    double sectionStart, sectionEnd, reflectionT, reflectionX;
    roContactStats stats;
    long warnings[RO_WARN_COUNT];
    double wall, tCat, tOde, tCoupling, staticForce;
} Run;

static void freeRun(Run *r) {
    free(r->t);
    free(r->x);
    free(r->f);
    free(r->ff);
    free(r->dz);
    free(r->up);
}

/* Runs one speed on the catenary (in its form-found static state).  1 on success; else 0 with
 * the message printed. */
static int runSpeed(const Options *o, const Model *m, ancfCatenary *cat, double kmh, Run *r) {
    char err[RO_ERR_MAX];
    memset(r, 0, sizeof *r);
    r->kmh = kmh;
    double v = kmh / 3.6;
    int ex = ancfCatenaryExtraSpans(cat), spans = o->spans;
    double x0 = ancfCatenarySupportX(cat, ex), x1 = ancfCatenarySupportX(cat, ex + spans);
    int a0 = (spans - 2) / 2; /* the section: spans a0, a0 + 1 of the defined ones (0-based) */
    r->sectionStart = ancfCatenarySupportX(cat, ex + a0) - x0;
    r->sectionEnd = ancfCatenarySupportX(cat, ex + a0 + 2) - x0;
    /* the left end's reflection: t = 2 e / (c - v) (the comment at EN_EXTRA_SPANS) */
    const ancfCatenaryDef *cd = ancfCatenaryGetDef(cat);
    double c = sqrt(cd->contactWire.tension / cd->contactWire.rhoA);
    r->reflectionT = v < c ? 2.0 * x0 / (c - v) : INFINITY;
    r->reflectionX = v * r->reflectionT;
    /* steps: the head from the first support to just before the last (the last support is
     * the wire's end without extra spans: the head must stay under the wire) */
    double H = m->stepper.catenary.h;
    int steps = (int)ceil((x1 - x0) / (v * H) - 1e-9) - 1;
    if (steps < 1) steps = 1;
    int n = steps + 1;
    r->t = malloc(sizeof(double) * n);
    r->x = malloc(sizeof(double) * n);
    r->f = malloc(sizeof(double) * n);
    r->ff = malloc(sizeof(double) * n);
    r->dz = malloc(sizeof(double) * n);
    r->up = malloc(sizeof(double) * n * SECTION_SUPPORTS);
    if (!r->t || !r->x || !r->f || !r->ff || !r->dz || !r->up) {
        fprintf(stderr, "en50318: %g km/h: out of memory for %d samples\n", kmh, n);
        return 0;
    }
    /* the supports of the section and the wire's static height there (form-found, without
     * the pantograph: the uplift is measured from the catenary's own static position) */
    ancfMesh *mesh = ancfCatenaryMesh(cat);
    int cw = ancfCatenaryContactWire(cat);
    ancfPoint sp[SECTION_SUPPORTS];
    double z0[SECTION_SUPPORTS];
    for (int k = 0; k < SECTION_SUPPORTS; k++) {
        double xs = ancfCatenarySupportX(cat, ex + a0 + k), rr[2];
        r->supportIndex[k] = a0 + k;
        r->supportX[k] = xs - x0;
        sp[k].wire = cw;
        /* a support at a line end (no extra spans) is the wire's end: x there may miss the
         * wire by round-off */
        if (ancfWireLocateX(mesh, cw, xs, &sp[k].s, NULL, 0) != ANCF_OK)
            sp[k].s = ex + a0 + k == 0 ? 0.0 : ancfWireLength(mesh, cw);
        if (ancfWireEval(mesh, sp[k], rr, NULL, NULL, err, sizeof err) != ANCF_OK) {
            fprintf(stderr, "en50318: support at x = %g m: %s\n", xs, err);
            return 0;
        }
        z0[k] = rr[1];
    }

    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -9.81);
    roStepper *st = NULL;
    roPantograph *p = NULL;
    roPantographDef pd = m->panto;
    pd.speed = v;
    pd.startX = x0;
    roStatus s = roStepperCreate(world, cat, &m->stepper, &st, err, sizeof err);
    if (s == RO_OK) s = roStepperAddPantograph(st, &pd, &p, err, sizeof err);
    if (s == RO_OK) s = roStepperStart(st, err, sizeof err);
    if (s != RO_OK) {
        fprintf(stderr, "en50318: %g km/h: %s: %s\n", kmh, roStatusName(s), err);
        roStepperDestroy(st);
        dWorldDestroy(world);
        return 0;
    }
    r->staticForce = roPantographStaticForce(p);
    roPantographState ps;
    roPantographGetState(p, &ps);
    double head0 = ps.headHeight;
    int progress = o->progress || isatty(STDERR_FILENO);
    int decile = 0; /* progress: the last tenth of the run reported */
    double tStart = cliNow();
    for (int i = 0; i < n; i++) {
        if (i > 0) {
            s = roStepperStep(st, err, sizeof err);
            if (s != RO_OK) {
                fprintf(stderr, "en50318: %g km/h: %s: %s\n", kmh, roStatusName(s), err);
                roStepperDestroy(st);
                dWorldDestroy(world);
                return 0;
            }
            roPantographGetState(p, &ps);
        }
        r->t[i] = ps.time;
        r->x[i] = ps.x - x0;
        r->f[i] = ps.contactForce;
        r->dz[i] = ps.headHeight - head0;
        for (int k = 0; k < SECTION_SUPPORTS; k++) {
            double rr[2];
            ancfWireEval(mesh, sp[k], rr, NULL, NULL, NULL, 0);
            r->up[k * n + i] = rr[1] - z0[k];
        }
        if (progress && i > 0 && 10 * i / steps > decile) {
            decile = 10 * i / steps;
            fprintf(stderr, "en50318: %g km/h %3d %% (t = %.2f s", kmh, 10 * decile, ps.time);
            if (o->timing) fprintf(stderr, ", %.1f s wall", cliNow() - tStart);
            fprintf(stderr, ")\n");
        }
    }
    r->wall = cliNow() - tStart;
    r->n = n;
    roStepperTimings(st, &r->tCat, &r->tOde, &r->tCoupling);
    for (int w = 0; w < RO_WARN_COUNT; w++)
        r->warnings[w] = roStepperWarningCount(st, (roWarning)w);
    roStepperDestroy(st);
    dWorldDestroy(world);

    roStatsDef sd = m->stats;
    sd.sectionStart = r->sectionStart;
    sd.sectionEnd = r->sectionEnd;
    s = roContactStatistics(&sd, r->x, r->f, n, r->supportX, r->up, SECTION_SUPPORTS, &r->stats,
                            r->ff, err, sizeof err);
    if (s != RO_OK) {
        fprintf(stderr, "en50318: %g km/h: statistics: %s: %s\n", kmh, roStatusName(s), err);
        return 0;
    }
    return 1;
}

/* The time series of a run. */
static int writeForceCsv(const Run *r, int file) {
    FILE *f = cliRunFolderOpen(&gRun, file);
    if (!f) return 0;
    fprintf(f, "t_s,head_x_m,force_raw_N,force_filtered_N,head_displacement_m");
    for (int k = 0; k < SECTION_SUPPORTS; k++)
        fprintf(f, ",uplift_support%d_x%.0fm_m", r->supportIndex[k], r->supportX[k]);
    fprintf(f, "\n");
    for (int i = 0; i < r->n; i++) {
        fprintf(f, "%.6f,%.6f,%.6f,%.6f,%.9f", r->t[i], r->x[i], r->f[i], r->ff[i], r->dz[i]);
        for (int k = 0; k < SECTION_SUPPORTS; k++)
            fprintf(f, ",%.9f", r->up[k * r->n + i]);
        fprintf(f, "\n");
    }
    return cliRunFolderClose(&gRun, f, file);
}

/* --- plots (optional: gnuplot) --------------------------------------------------------- */

/* s as a gnuplot single-quoted string (a quote is written ''; --out holds no control
 * characters: refused with the options). */
static void gnuplotString(FILE *g, const char *s) {
    fputc('\'', g);
    for (; *s; s++) {
        if (*s == '\'') fputc('\'', g);
        fputc(*s, g);
    }
    fputc('\'', g);
}

/* gnuplot's end, reaped (cliReapChild); 1 when it exited with status 0. */
static int reapGnuplot(pid_t pid) {
    int status = 0;
    return cliReapChild(pid, &status) && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/* Plots a run's CSV into its PNG in the temporary folder.  1 when gnuplot wrote it; else 0
 * with the message printed and no PNG left (a plot is optional: the run goes on). */
static int plotRun(const Run *r, int csvFile, int pngFile) {
    int pipeFd[2];
    if (pipe(pipeFd) != 0) return 0;
    fcntl(pipeFd[1], F_SETFD, FD_CLOEXEC);
    cliSignalsHold(1);
    pid_t pid = fork();
    if (pid == 0) { /* the child: our signal handling is not gnuplot's */
        cliCleanupForget();
        cliSignalsHold(0);
        if (dup2(pipeFd[0], STDIN_FILENO) < 0) _exit(127);
        close(pipeFd[0]);
        int devnull = open("/dev/null", O_WRONLY);
        if (devnull >= 0) dup2(devnull, STDOUT_FILENO); /* stdout is the report's */
        execlp("gnuplot", "gnuplot", (char *)NULL);
        _exit(127);
    }
    if (pid > 0) cliCleanupChild(pid);
    cliSignalsHold(0);
    close(pipeFd[0]);
    FILE *g = pid > 0 ? fdopen(pipeFd[1], "w") : NULL;
    if (!g) close(pipeFd[1]);
    int ok = 0;
    if (g) {
        struct sigaction ignore, before;
        memset(&ignore, 0, sizeof ignore);
        ignore.sa_handler = SIG_IGN;
        sigaction(SIGPIPE, &ignore, &before);
        fprintf(g, "set terminal pngcairo size 1000,900\nset output ");
        gnuplotString(g, gRun.path[pngFile]);
        fprintf(g,
                "\nset datafile separator ','\nset multiplot layout 3,1 title 'EN 50318 at %g "
                "km/h: Fm %.1f N, sigma %.1f N in the analysis section (between the dashed "
                "lines)'\nset grid\nset xlabel 'head x from the first "
                "support [m]'\nset arrow 1 from %g, graph 0 to %g, graph 1 nohead dt 2\n"
                "set arrow 2 from %g, graph 0 to %g, graph 1 nohead dt 2\n"
                "set ylabel 'contact force [N]'\nplot ",
                r->kmh, r->stats.mean, r->stats.sigma, r->sectionStart, r->sectionStart,
                r->sectionEnd, r->sectionEnd);
        gnuplotString(g, gRun.path[csvFile]);
        fprintf(g, " skip 1 u 2:3 w l lc rgb '#b0b0b0' t 'raw', '' skip 1 u 2:4 w l lw 2 "
                   "t 'filtered'\nset ylabel 'head displacement [mm]'\nplot ");
        gnuplotString(g, gRun.path[csvFile]);
        fprintf(g, " skip 1 u 2:($5*1000) w l t 'head'\nset ylabel 'uplift at support [mm]'\n"
                   "plot ");
        gnuplotString(g, gRun.path[csvFile]);
        for (int k = 0; k < SECTION_SUPPORTS; k++)
            fprintf(g, "%s skip 1 u 2:($%d*1000) w l t 'support %d (x = %.0f m)'", k ? ", ''" : "",
                    6 + k, r->supportIndex[k], r->supportX[k]);
        fprintf(g, "\nunset multiplot\n");
        int wrote = !ferror(g);
        wrote = fclose(g) == 0 && wrote;
        ok = reapGnuplot(pid) && wrote;
        sigaction(SIGPIPE, &before, NULL);
    } else if (pid > 0) {
        kill(pid, SIGTERM);
        reapGnuplot(pid);
    }
    struct stat st;
    if (ok && !(stat(gRun.path[pngFile], &st) == 0 && st.st_size > 0)) ok = 0;
    if (!ok) {
        unlink(gRun.path[pngFile]);
        fprintf(stderr, "en50318: gnuplot did not write %s: no plot for %g km/h\n",
                gRun.name[pngFile], r->kmh);
    }
    return ok;
}

/* --- report ---------------------------------------------------------------------------- */

/* Prints a run's table; adds its passed and judged cells. */
static void printReport(const Options *o, const Run *r, int *passed, int *judged) {
    const Ranges *rg = rangesOf(r->kmh);
    double v[S_COUNT];
    statValues(&r->stats, v);
    printf("\n%g km/h: analysis section x = %.0f .. %.0f m (spans %d and %d of %d), %d samples; "
           "filter: Butterworth order %d at %g Hz, forward and backward; static force %.1f N\n",
           r->kmh, r->sectionStart, r->sectionEnd, r->supportIndex[0] + 1, r->supportIndex[0] + 2,
           o->spans, r->stats.samples, o->filterOrder, o->cutoffHz, r->staticForce);
    printf("  %-27s %12s   %-18s %s\n", "output", "value", "range", "result");
    int p = 0, j = 0;
    for (int k = 0; k < S_COUNT; k++) {
        char val[32], range[40];
        double scale = k == S_UPLIFT ? 1e3 : k == S_LOSS ? 100.0 : 1.0;
        const char *unit = k == S_UPLIFT ? "mm" : k == S_LOSS ? "%" : "N";
        snprintf(val, sizeof val, "%.*f %s", k == S_LOSS ? 2 : 1, v[k] * scale, unit);
        const char *res = "-";
        if (rg) {
            snprintf(range, sizeof range, "%g .. %g %s", rg->lo[k] * scale, rg->hi[k] * scale,
                     unit);
            if (k == S_LOSS) snprintf(range, sizeof range, "0 %%");
            int ok = v[k] >= rg->lo[k] && v[k] <= rg->hi[k];
            res = ok ? "pass" : "FAIL";
            p += ok;
            j++;
        } else
            snprintf(range, sizeof range, "(none at %g km/h)", r->kmh);
        printf("  %-27s %12s   %-18s %s\n", kOutputName[k], val, range, res);
    }
    if (r->stats.maxUpliftSupport >= 0)
        printf("  (largest uplift at support %d, x = %.0f m)\n",
               r->supportIndex[r->stats.maxUpliftSupport], r->supportX[r->stats.maxUpliftSupport]);
    if (isfinite(r->reflectionT)) {
        int late = r->reflectionX > r->sectionEnd;
        printf("  left-end reflection reaches the head at t = %.2f s, x = %.0f m: %s\n",
               r->reflectionT, r->reflectionX,
               late ? "after the section"
                    : "INSIDE or before the section's end (raise --extra-spans)");
    }
    if (rg)
        printf("  %g km/h: %d of %d outputs within the EN 50318 ranges\n", r->kmh, p, j);
    else
        printf("  %g km/h: no EN 50318 ranges at this speed\n", r->kmh);
    printf("  warnings:");
    int any = 0;
    for (int w = 0; w < RO_WARN_COUNT; w++)
        if (r->warnings[w] > 0)
            printf("%s %s x %ld", any++ ? "," : "", roWarningName((roWarning)w), r->warnings[w]);
    printf("%s\n", any ? "" : " none");
    if (o->timing) {
        double simT = r->t[r->n - 1];
        printf("  timing: %.2f s wall for %.3f s simulated (real-time factor %.2f); catenary "
               "%.2f s (%.0f %%), ODE %.2f s (%.0f %%), coupling %.2f s (%.0f %%)\n",
               r->wall, simT, simT / r->wall, r->tCat, 100 * r->tCat / r->wall, r->tOde,
               100 * r->tOde / r->wall, r->tCoupling, 100 * r->tCoupling / r->wall);
    }
    fflush(stdout);
    *passed += p;
    *judged += j;
}

static int writeStatsCsv(const Run *runs, int count) {
    FILE *f = cliRunFolderOpen(&gRun, F_STATS);
    if (!f) return 0;
    fprintf(f, "speed_km_h,output,value,unit,range_low,range_high,result\n");
    for (int i = 0; i < count; i++) {
        const Ranges *rg = rangesOf(runs[i].kmh);
        double v[S_COUNT];
        statValues(&runs[i].stats, v);
        for (int k = 0; k < S_COUNT; k++) {
            fprintf(f, "%g,%s,%.9g,%s,", runs[i].kmh, kOutputKey[k], v[k], kOutputUnit[k]);
            if (rg)
                fprintf(f, "%g,%g,%s\n", rg->lo[k], rg->hi[k],
                        v[k] >= rg->lo[k] && v[k] <= rg->hi[k] ? "pass" : "fail");
            else
                fprintf(f, ",,\n");
        }
    }
    return cliRunFolderClose(&gRun, f, F_STATS);
}

/* Every resolved parameter of the run, as JSON. */
static int writeParams(const Options *o, const Model *m, ancfCatenary *cat) {
    FILE *f = cliRunFolderOpen(&gRun, F_PARAMS);
    if (!f) return 0;
    const ancfCatenaryDef *d = ancfCatenaryGetDef(cat);
    const roPantographDef *p = &m->panto;
    const ancfDynamicsDef *dd = &m->stepper.catenary;
    int ex = ancfCatenaryExtraSpans(cat);
    fprintf(f, "{\n  \"program\": \"en50318\",\n  \"case\": \"EN 50318:2002 reference case\",\n");
    /* ODE's configuration string: its words are letters, digits and underscores */
    fprintf(f, "  \"versions\": {\"railode\": \"%s\", \"odeConfiguration\": \"%s\"},\n",
            roVersion(), dGetConfiguration());
    fprintf(f, "  \"speeds_km_h\": [");
    for (int i = 0; i < o->speedCount; i++)
        fprintf(f, "%s%.15g", i ? ", " : "", o->speedKmh[i]);
    fprintf(f,
            "],\n  \"run\": {\"startX_m\": %.15g, \"endX_m\": %.15g, \"frame\": \"head x from the "
            "first support of the spans\", \"sectionStart_m\": %.15g, \"sectionEnd_m\": %.15g},\n",
            ancfCatenarySupportX(cat, ex), ancfCatenarySupportX(cat, ex + o->spans),
            ancfCatenarySupportX(cat, ex + (o->spans - 2) / 2) - ancfCatenarySupportX(cat, ex),
            ancfCatenarySupportX(cat, ex + (o->spans + 2) / 2) - ancfCatenarySupportX(cat, ex));
    fprintf(f,
            "  \"stepper\": {\"macroStep_s\": %.15g, \"subSteps\": %d, \"prediction\": \"%s\", "
            "\"scheme\": \"%s\", \"rhoInf\": %.15g, \"maxIterations\": %d, \"tolResidual_N\": "
            "%.15g, \"tolCorrection_m\": %.15g, \"refactor\": %d},\n",
            dd->h, m->stepper.subSteps, kPredictions[o->prediction], kSchemes[o->scheme],
            dd->rhoInf, dd->maxIterations, dd->tolResidual, dd->tolCorrection, (int)dd->refactor);
    fprintf(f, "  \"pantograph\": {\"levelCount\": %d, \"mass_kg\": [", p->levelCount);
    for (int i = 0; i < p->levelCount; i++)
        fprintf(f, "%s%.15g", i ? ", " : "", p->mass[i]);
    fprintf(f, "], \"stiffness_N_m\": [");
    for (int i = 0; i < p->levelCount; i++)
        fprintf(f, "%s%.15g", i ? ", " : "", p->stiffness[i]);
    fprintf(f, "], \"damping_N_s_m\": [");
    for (int i = 0; i < p->levelCount; i++)
        fprintf(f, "%s%.15g", i ? ", " : "", p->damping[i]);
    fprintf(f,
            "],\n    \"upliftForce_N\": %.15g, \"upliftLevel\": %d, \"aeroA_N\": %.15g, "
            "\"aeroB_N_s2_m2\": %.15g, \"aeroLevel\": %d, \"weight\": %d, \"y_m\": %.15g, "
            "\"baseHeight_m\": %.15g,\n    \"contact\": {\"mode\": \"%s\", \"stiffness_N_m\": "
            "%.15g, \"damping_N_s_m\": %.15g, \"wireRadius_m\": %.15g, \"geometry\": \"%s\"},\n"
            "    \"strip\": {\"length_m\": %.15g, \"workingWidth_m\": %.15g, \"hornDrop_m\": "
            "%.15g, \"thickness_m\": %.15g, \"depth_m\": %.15g}},\n",
            p->upliftForce, p->upliftLevel, p->aeroA, p->aeroB, p->aeroLevel, p->weight, p->y,
            p->baseHeight, kContactModes[o->contactMode], p->contact.stiffness, p->contact.damping,
            p->contact.wireRadius, p->contact.geometry == RO_GEOMETRY_PLANAR ? "planar" : "strip",
            p->strip.length, p->strip.workingWidth, p->strip.hornDrop, p->strip.thickness,
            p->strip.depth);
    fprintf(f,
            "  \"statistics\": {\"sampleRate_Hz\": %.15g, \"cutoff_Hz\": %.15g, \"order\": %d, "
            "\"passes\": \"forward and backward\"},\n",
            m->stats.sampleRate, m->stats.cutoff, m->stats.order);
    fprintf(f,
            "  \"catenary\": {\"spanCount\": %d, \"extraSpans\": %d, \"spanLength_m\": %.15g, "
            "\"encumbrance_m\": %.15g, \"contactWireHeight_m\": %.15g, \"presag_m\": %.15g,\n",
            d->spanCount, d->extraSpans, d->spanLength, d->encumbrance, d->contactWireHeight,
            d->presag);
    fprintf(f, "    \"dropperSet\": \"%s\", \"droppersPerSpan\": %d, \"dropperX_m\": [",
            kDropperSets[o->dropperSet], d->droppersPerSpan);
    for (int k = 0; k < d->droppersPerSpan; k++)
        fprintf(f, "%s%.15g", k ? ", " : "", d->dropperX[k]);
    fprintf(f,
            "],\n    \"dropperStiffness_N_m\": %.15g, \"dropperDamping_N_s_m\": %.15g, "
            "\"dropperLaw\": %d, \"dropperMass_kg\": %.15g, \"contactClampMass_kg\": %.15g, "
            "\"messengerClampMass_kg\": %.15g,\n",
            d->dropperStiffness, d->dropperDamping, (int)d->dropperLaw, d->dropperMass,
            d->contactClampMass, d->messengerClampMass);
    const ancfCatenaryWire *w[2] = {&d->contactWire, &d->messengerWire};
    const char *wn[2] = {"contactWire", "messengerWire"};
    for (int i = 0; i < 2; i++)
        fprintf(f,
                "    \"%s\": {\"tension_N\": %.15g, \"rhoA_kg_m\": %.15g, \"EA_N\": %.15g, "
                "\"EI_N_m2\": %.15g, \"alpha_1_s\": %.15g, \"beta_s\": %.15g},\n",
                wn[i], w[i]->tension, w[i]->rhoA, w[i]->EA, w[i]->EI, w[i]->alpha, w[i]->beta);
    fprintf(f,
            "    \"messengerSupport\": %d, \"messengerSupportStiffness_N_m\": %.15g, "
            "\"steadyArmStiffness_N_m\": %.15g, \"steadyArmDamping_N_s_m\": %.15g, "
            "\"steadyArmMass_kg\": %.15g, \"ends\": \"%s\",\n",
            (int)d->messengerSupport, d->messengerSupportStiffness, d->steadyArmStiffness,
            d->steadyArmDamping, d->steadyArmMass, kWireEnds[d->ends == ANCF_CAT_ENDS_FIXED]);
    fprintf(f,
            "    \"stagger_m\": %.15g, \"elementLength_m\": %.15g, \"gravity_m_s2\": %.15g, "
            "\"formTolerance_m\": %.15g}\n}\n",
            d->stagger, d->elementLength, d->gravity, d->formTolerance);
    return cliRunFolderClose(&gRun, f, F_PARAMS);
}

/* --- main ------------------------------------------------------------------------------ */

int main(int argc, char **argv) {
    Options opt;
    int rc = parseOptions(argc, argv, &opt);
    if (rc >= 0) return rc;
    char err[RO_ERR_MAX];

    /* the definitions, checked whole before anything is built or written */
    Model model;
    buildModel(&opt, &model);
    ancfStatus as = ancfCatenaryDefValidate(&model.cat, err, sizeof err);
    roStatus s = as == ANCF_OK ? roPantographDefValidate(&model.panto, err, sizeof err) : RO_OK;
    if (as != ANCF_OK || s != RO_OK) {
        fprintf(stderr, "en50318: %s (see en50318 --help)\n", err);
        return CLI_EXIT_USAGE;
    }
    int plots = cliOnPath("gnuplot");
    rc = prepareOutput(&opt);
    const char *dir = gRun.dir;
    if (rc >= 0) return rc;
    if (!plots)
        fprintf(stderr, "en50318: gnuplot is not on PATH: no plots (the CSV files hold "
                        "the data)\n");

    dInitODE2(0);
    ancfCatenary *cat = NULL;
    double t0 = cliNow();
    as = ancfCatenaryCreate(&model.cat, &cat, err, sizeof err);
    double tForm = cliNow() - t0;
    if (as != ANCF_OK) {
        fprintf(stderr, "en50318: form finding: %s: %s\n", ancfStatusName(as), err);
        cliCleanupNow();
        dCloseODE();
        return CLI_EXIT_FAILED;
    }
    const ancfCatenaryReport *rep = ancfCatenaryGetReport(cat);
    printf("EN 50318:2002 reference case: %d spans of %g m (+%d at each end), %s droppers, "
           "steady arm %g N/m; pantograph %s contact k = %g N/m, uplift %g N; macro step %g s, "
           "%d ODE sub-steps, %s scheme\n",
           opt.spans, model.cat.spanLength, opt.extraSpans, kDropperSets[opt.dropperSet],
           opt.steadyArmStiffness, kContactModes[opt.contactMode], opt.contactStiffness,
           opt.upliftForce, opt.macroStep, opt.subSteps, kSchemes[opt.scheme]);
    printf("form finding: %s, height error %.4f mm", rep->converged ? "converged" : "NOT converged",
           rep->maxHeightError * 1e3);
    if (opt.timing) printf(", %.2f s", tForm);
    printf("\n");
    fflush(stdout);
    int ok = writeParams(&opt, &model, cat);

    Run runs[MAX_SPEEDS];
    int done = 0, passed = 0, judged = 0;
    for (int i = 0; ok && i < opt.speedCount; i++) {
        if (i > 0 && ancfCatenaryRestoreStatic(cat, err, sizeof err) != ANCF_OK) {
            fprintf(stderr, "en50318: restoring the static state: %s\n", err);
            ok = 0;
            break;
        }
        ok = runSpeed(&opt, &model, cat, opt.speedKmh[i], &runs[i]);
        done = i + 1;
        if (ok) ok = writeForceCsv(&runs[i], F_FORCE(i));
        if (ok) printReport(&opt, &runs[i], &passed, &judged);
        if (ok && plots) plotRun(&runs[i], F_FORCE(i), F_PLOT(i));
    }
    if (ok) ok = writeStatsCsv(runs, opt.speedCount);
    if (ok)
        ok = cliRunFolderCommit(&gRun, opt.force);
    else
        cliCleanupNow();
    if (ok) {
        printf("\nsummary:");
        if (judged > 0)
            printf(" %d of %d cells within the EN 50318 ranges (%s)", passed, judged,
                   passed == judged ? "all pass" : "some fail");
        else
            printf(" no EN 50318 ranges at the speeds run");
        printf("; results in %s\n", dir);
    }
    for (int i = 0; i < done; i++)
        freeRun(&runs[i]);
    ancfCatenaryDestroy(cat);
    dCloseODE();
    return cliFinishOutput("en50318", ok ? CLI_EXIT_OK : CLI_EXIT_FAILED);
}
