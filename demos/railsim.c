/* railsim.c - the integrated simulation: the vehicle on its rails (wheel-rail contact), the
 * pantograph on its roof, the flexible catenary above, in one stepper (the seed paper's
 * section 5 as a program).  `railsim --help` lists the options.
 *
 * What a run does (rsScenario, demos/scenario.h, gives every parameter):
 *   1. builds the profiles, the track with its irregularity (fading in ahead of the leading
 *      wheelset, so that the vehicle starts at rest on the design track), the catenary by
 *      form finding (ancfCatenaryCreate);
 *   2. the settling phase (the seed's Fig. 9): the model at rest, the pantograph pressed
 *      on the wire by its static uplift force, for run.settle_time seconds: the static
 *      state of the stepper's start (catenary under the static contact force, suspension
 *      preloads) is the settled one, and this phase shows it (the contact force's drift
 *      over the phase is printed: a static state that was not in equilibrium would move);
 *   3. the run: the same model built again at run.speed (every body moving at it, the
 *      wheelsets spinning), the pantograph's head from the first support of the defined
 *      spans to the last (run.length, the seed's 600 m, is the vehicle's run along the
 *      track and must fit under the wire);
 *   4. statistics (EN 50318 evaluation of the middle section, roContactStatistics) and a
 *      wheel-rail summary; the run folder: scenario.json (the resolved parameters, versions,
 *      seed, source revision, the statistics), timeseries.csv, settle.csv, statistics.csv,
 *      scenario.ini (the resolved scenario, loadable), plots with gnuplot.
 * With --compare (or run.compare = 1) the run is made three times, under the flexible
 * catenary, a rigid wire fixed at the catenary's static shape, and a lumped spring whose
 * stiffness follows the catenary's static elasticity along the span (below), and the
 * statistics are printed side by side.
 *
 * The lumped catenary: the wire point above the head is massless and held by a spring of
 * stiffness k(x) = 1 / e(x) to its static height z0(x), e(x) the catenary's static
 * elasticity at x (ancfCatenaryElasticity under the static uplift force, sampled every
 * LUMPED_DX over one middle span and repeated span by span: the spans of the defined line
 * are alike).  A massless point has no state: it follows the head quasi-statically, so
 * the two springs (contact stiffness k_c, catenary k) act in series:
 *     z_w = (k z0 + k_c (z_h + r)) / (k + k_c)   while the head presses (z_h + r > z0),
 * z_h the head's working surface, r the wire radius (derivation: k_c (z_h - (z_w - r)) =
 * k (z_w - z0)).  This needs the penalty contact without damping (RO_CONTACT_PENALTY: its
 * force is k_c times the penetration); other modes, or a contact damping, are refused for
 * the lumped model before anything runs. */
#include <cJSON.h>
#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <ini.h>
#include <ode/ode.h>

#include "ancf_catenary.h"
#include "cli.h"
#include "railode.h"
#include "ro_stats.h"
#include "scenario.h"
#include "wr_profile.h"
#include "wr_track.h"

#ifndef RAILSIM_REVISION
#define RAILSIM_REVISION "unknown"
#endif

#define LUMPED_DX                                                                                  \
    0.5 /* sampling of the lumped model's elasticity along a span [m] [choice:                     \
           droppers 4.5..6 m apart; 0.5 m resolves the dips at each] */
#define SECTION_SUPPORTS_MAX 8 /* supports of the statistics' section whose uplift is recorded */

/* --- options ---------------------------------------------------------------------------- */

static void usage(FILE *f) {
    fprintf(f, "railsim - the integrated railway simulation: vehicle on its rails, pantograph on\n"
               "          the roof, flexible catenary (the seed paper's section 5).\n"
               "\n"
               "usage: railsim [SCENARIO.ini] [options]\n"
               "  SCENARIO.ini          a scenario file (first argument only): its keys over the\n"
               "                        preset's (default: the embedded default, preset seed)\n"
               "  --preset NAME         start from a built-in scenario (--list-presets)\n"
               "  --set SECTION.KEY=V   one value over the file's (repeatable; after the file)\n"
               "  --dump-default        write the resolved scenario (preset, file, --set) as a\n"
               "                        commented scenario file on stdout and stop\n"
               "  --list-presets        the built-in scenarios, a line each\n"
               "  --compare             run under the flexible, a rigid and a lumped catenary and\n"
               "                        compare (as run.compare = 1)\n"
               "  --out DIR             the run folder (default: a new out/railsim-DATE-TIME)\n"
               "  --force               replace an earlier run's folder DIR after this run\n"
               "                        completed (only a folder of railsim's own files)\n"
               "  --quiet               no progress line (it is shown only on a terminal anyway)\n"
               "Without arguments: the seed's integrated case (vehicle of its Table 1 completed\n"
               "for roll, S1002 on UIC60 1:40, 600 m of irregular straight track, 10 spans of the\n"
               "EN 50318 catenary, one pantograph on the roof, 250 km/h).  It prints the seed's\n"
               "Table 2 (Fm, sigma, actual max and min) with the other EN 50318 outputs and a\n"
               "wheel-rail summary, and writes the run folder: scenario.json, scenario.ini,\n"
               "timeseries.csv, settle.csv, statistics.csv and plots (gnuplot, when installed).\n"
               "Ctrl-C stops the run: what was computed is written, marked partial in\n"
               "scenario.json, into DIR-partial.  Every key of a scenario file, with its unit,\n"
               "range and the source of its default: railsim --dump-default; ready files in\n"
               "demos/scenarios/.\n"
               "\n");
    cliPrintExitCodes(f);
}

enum { O_PRESET, O_SET, O_DUMP, O_LIST, O_COMPARE, O_OUT, O_FORCE, O_QUIET, O_COUNT };
static const cliOption kOptions[O_COUNT] = {{"preset", 1},       {"set", CLI_VALUE_REPEATED},
                                            {"dump-default", 0}, {"list-presets", 0},
                                            {"compare", 0},      {"out", 1},
                                            {"force", 0},        {"quiet", 0}};

/* --- Ctrl-C ----------------------------------------------------------------------------- */

static volatile sig_atomic_t gStop = 0;
static void onSignal(int sig) { gStop = sig; }
static void catchSignals(void) {
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    int sigs[3] = {SIGINT, SIGTERM, SIGHUP};
    for (int i = 0; i < 3; i++) {
        struct sigaction old;
        if (sigaction(sigs[i], NULL, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(sigs[i], &sa, NULL);
    }
}

/* --- the model -------------------------------------------------------------------------- */

/* What every run of a scenario shares (built once). */
typedef struct Shared {
    const rsScenario *sc;
    wrProfile *wheel, *rail;
    wrIrregularity *irr;
    wrTrack *track;
    ancfCatenary *cat;
    int supports;                              /* supports inside the statistics' section */
    double supportX[SECTION_SUPPORTS_MAX];     /* their track positions [m] */
    ancfPoint supportPt[SECTION_SUPPORTS_MAX]; /* the contact wire's point there */
    double supportZ0[SECTION_SUPPORTS_MAX];    /* its height in the form-found state [m] */
    int lumpedN;                               /* samples of the lumped stiffness over one span */
    double lumpedX0, lumpedSpan;               /* the span they cover: start [m], length [m] */
    int lumpedSpanIndex;                       /* its index among the defined spans */
    double *lumpedK;                           /* [N/m] */
} Shared;

/* The wire the head sees in the rigid and lumped models (roRigidWireFn's user). */
typedef struct WireModel {
    const Shared *sh;
    int lumped;
    int count;
    roPantograph *p[RS_PANTOGRAPHS_MAX];      /* NULL before the stepper's start */
    double surfaceOffset[RS_PANTOGRAPHS_MAX]; /* working surface - head body's z [m] */
    double kc[RS_PANTOGRAPHS_MAX], r[RS_PANTOGRAPHS_MAX], f0[RS_PANTOGRAPHS_MAX];
} WireModel;

static double lumpedStiffness(const Shared *sh, double x) {
    double u = fmod(x - sh->lumpedX0, sh->lumpedSpan);
    if (u < 0) u += sh->lumpedSpan;
    double q = u / LUMPED_DX;
    int i = (int)q;
    if (i >= sh->lumpedN - 1) i = sh->lumpedN - 2;
    double w = q - i;
    return sh->lumpedK[i] * (1.0 - w) + sh->lumpedK[i + 1] * w;
}

/* The smallest and largest of the lumped model's stiffness [N/m]. */
static void lumpedRange(const Shared *sh, double *lo, double *hi) {
    *lo = INFINITY, *hi = 0.0;
    for (int i = 0; i < sh->lumpedN; i++)
        *lo = fmin(*lo, sh->lumpedK[i]), *hi = fmax(*hi, sh->lumpedK[i]);
}

static void wireFn(void *user, double x, double t, double *z, double *vz) {
    (void)t;
    const WireModel *wm = user;
    double z0;
    if (ancfCatenaryStaticHeight(wm->sh->cat, x, &z0, NULL, 0) != ANCF_OK) z0 = NAN;
    *z = z0;
    *vz = 0.0;
    if (!wm->lumped) return;
    /* the pantograph under this x: the nearest one */
    int j = 0;
    double best = INFINITY;
    for (int i = 0; i < wm->count; i++) {
        if (!wm->p[i]) continue;
        roPantographState s;
        roPantographGetState(wm->p[i], &s);
        if (fabs(s.x - x) < best) best = fabs(s.x - x), j = i;
    }
    double k = lumpedStiffness(wm->sh, x);
    if (!wm->p[j]) { /* the start: the static state under the static force */
        *z = z0 + wm->f0[0] / k;
        return;
    }
    dBodyID head = roPantographBody(wm->p[j], 0);
    double zh = dBodyGetPosition(head)[2] + wm->surfaceOffset[j];
    double vh = dBodyGetLinearVel(head)[2];
    double kc = wm->kc[j], r = wm->r[j];
    if (zh + r > z0) {
        *z = (k * z0 + kc * (zh + r)) / (k + kc);
        *vz = kc * vh / (k + kc);
    }
}

/* One run's record: one row per macro step. */
typedef struct Series {
    int cols, rows, cap;
    const char **name; /* column names with units (static strings or owned) */
    char **owned;
    double *v; /* rows x cols, row-major */
} Series;

static int seriesInit(Series *s, int cols, int cap) {
    memset(s, 0, sizeof *s);
    s->cols = cols;
    s->cap = cap;
    s->name = calloc((size_t)cols, sizeof *s->name);
    s->owned = calloc((size_t)cols, sizeof *s->owned);
    s->v = malloc(sizeof(double) * (size_t)cols * (size_t)cap);
    return s->name && s->owned && s->v;
}
static void seriesFree(Series *s) {
    if (s->owned)
        for (int i = 0; i < s->cols; i++)
            free(s->owned[i]);
    free(s->owned);
    free(s->name);
    free(s->v);
    memset(s, 0, sizeof *s);
}
static void seriesName(Series *s, int c, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static void seriesName(Series *s, int c, const char *fmt, ...) {
    char buf[96];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    free(s->owned[c]);
    s->owned[c] = strdup(buf);
    s->name[c] = s->owned[c] ? s->owned[c] : "unnamed_1";
}
static double *seriesRow(Series *s, int r) { return s->v + (size_t)r * (size_t)s->cols; }
/* The 1-based column of column c in the written CSV (gnuplot's numbering). */
static int seriesCsvColumn(const Series *s, int c) {
    int w = 0;
    for (int i = 0; i <= c && i < s->cols; i++)
        w += s->name[i] != NULL;
    return w;
}
static double seriesAt(const Series *s, int r, int c) {
    return s->v[(size_t)r * (size_t)s->cols + (size_t)c];
}

/* Columns of the run's time series. */
enum {
    C_T,
    C_CAR_X,
    C_PANTO0, /* per pantograph: x, force raw, force filtered, head dz, frame dz, wire z */
    C_PANTO_COLS = 6,
    C_UPLIFT0 = C_PANTO0 + RS_PANTOGRAPHS_MAX * C_PANTO_COLS, /* SECTION_SUPPORTS_MAX */
    C_BODY0 = C_UPLIFT0 + SECTION_SUPPORTS_MAX, /* dz car body, bogie 0, 1, wheelset 0..3 */
    C_LAT0 = C_BODY0 + 7,                       /* wheelset 0..3 lateral [m] */
    C_ROLL = C_LAT0 + 4,
    C_WHEEL0 = C_ROLL + 1, /* per wheel (8): Q, Y, xi, eta, phi, contact y on the rail */
    C_WHEEL_COLS = 6,
    C_COUNT = C_WHEEL0 + 8 * C_WHEEL_COLS
};

typedef struct Run {
    rsCatenaryModel model;
    Series ts;
    int steps;                     /* rows planned */
    int partial;                   /* 1 when stopped by a signal or a failure midway */
    char stopped[RO_ERR_MAX + 64]; /* why it stopped early ("" when complete) */
    roContactStats stats[RS_PANTOGRAPHS_MAX];
    int haveStats;
    double wall, tCat, tOde, tCoupling, tPanto, tWheelRail, tSusp, tOther;
    double staticForce[RS_PANTOGRAPHS_MAX];
    /* wheel-rail summary over the run */
    double maxQ, maxY, maxYQ, maxLat, minQ;
    int maxQWheel, maxYWheel, maxYQWheel;
    long flangeSamples;
    /* the settling phase (the flexible run only) */
    Series settle;
    double settleDrift;
} Run;

static const char *kModelName[3] = {"flexible", "rigid", "lumped"};

static int fail(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
static int fail(const char *fmt, ...) {
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "railsim: ");
    vfprintf(stderr, fmt, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    return 0;
}

static void sharedFree(Shared *sh) {
    ancfCatenaryDestroy(sh->cat);
    wrTrackDestroy(sh->track);
    wrIrregularityDestroy(sh->irr);
    wrProfileDestroy(sh->wheel);
    wrProfileDestroy(sh->rail);
    free(sh->lumpedK);
    memset(sh, 0, sizeof *sh);
}

/* Profiles, irregularity, track (scenario.c makes them as rsScenarioValidate checked them)
 * and the catenary by form finding; the supports of the statistics' section. */
static int sharedBuild(const rsScenario *sc, Shared *sh) {
    char err[RS_ERR_MAX];
    memset(sh, 0, sizeof *sh);
    sh->sc = sc;
    ancfStatus as = ancfCatenaryCreate(&sc->catenary, &sh->cat, err, sizeof err);
    if (as != ANCF_OK) return fail("[catenary] %s: %s", ancfStatusName(as), err);
    int total = ancfCatenarySpanCount(sh->cat);
    for (int i = 0; i <= total && sh->supports < SECTION_SUPPORTS_MAX; i++) {
        double xs = ancfCatenarySupportX(sh->cat, i);
        if (!(xs >= sc->stats.sectionStart - 1e-9 && xs <= sc->stats.sectionEnd + 1e-9)) continue;
        /* a held point: its wire coordinate and static height are found once (the uplift is
           measured from the catenary's own static position, without the pantograph) */
        ancfPoint pt = {ancfCatenaryContactWire(sh->cat), 0.0};
        double z0;
        ancfMesh *mesh = ancfCatenaryMesh(sh->cat);
        if (ancfWireLocateX(mesh, pt.wire, xs, &pt.s, err, sizeof err) != ANCF_OK ||
            ancfCatenaryStaticHeight(sh->cat, xs, &z0, err, sizeof err) != ANCF_OK)
            return fail("[statistics] the support at x = %g m: %s", xs, err);
        sh->supportX[sh->supports] = xs;
        sh->supportPt[sh->supports] = pt;
        sh->supportZ0[sh->supports++] = z0;
    }
    if (!sc->run.vehicle) return 1;
    if (!rsScenarioMakeProfiles(sc, &sh->wheel, &sh->rail, err, sizeof err) ||
        !rsScenarioMakeTrack(sc, &sh->irr, &sh->track, err, sizeof err))
        return fail("%s", err);
    /* a rail file already canted is canted again by the track: said, not refused (a worn
     * head is tilted too; wr_profile.h) */
    if (wrProfileGetWarnings(sh->rail) & (1u << WR_WARN_RAIL_TILTED))
        fprintf(stderr,
                "railsim: warning: [profiles] rail_file %s: the rail's head is tilted by %.4f rad "
                "(%s): the file looks canted already and the track cants it by %.4f rad more; "
                "turn it back with [profiles] rail_cant, or set [track] rail_inclination\n",
                sc->rail.file, wrProfileRailTilt(sh->rail), wrWarningName(WR_WARN_RAIL_TILTED),
                sc->track.railInclination);
    return 1;
}

/* The lumped model's stiffness over one middle span (computed once, on demand), sampled
 * under the static contact force f0 [N]. */
static int lumpedBuild(Shared *sh, double f0) {
    if (sh->lumpedK) return 1;
    char err[ANCF_ERR_MAX];
    int ex = ancfCatenaryExtraSpans(sh->cat), spans = sh->sc->catenary.spanCount;
    int a = ex + (spans - 1) / 2;
    sh->lumpedSpanIndex = (spans - 1) / 2;
    sh->lumpedX0 = ancfCatenarySupportX(sh->cat, a);
    sh->lumpedSpan = ancfCatenarySupportX(sh->cat, a + 1) - sh->lumpedX0;
    sh->lumpedN = (int)floor(sh->lumpedSpan / LUMPED_DX + 1e-9) + 1;
    sh->lumpedK = malloc(sizeof(double) * (size_t)sh->lumpedN);
    if (!sh->lumpedK) return fail("out of memory");
    for (int i = 0; i < sh->lumpedN; i++) {
        double x = sh->lumpedX0 + fmin(i * LUMPED_DX, sh->lumpedSpan), e;
        ancfStatus s = ancfCatenaryElasticity(sh->cat, x, f0, &e, err, sizeof err);
        if (s != ANCF_OK) return fail("lumped catenary: elasticity at x = %g m: %s", x, err);
        sh->lumpedK[i] = 1.0 / e;
    }
    return 1;
}

/* The level recorded as the pantograph's frame: level 1 (the articulation frame of the
 * EN 50318 two-mass model), the head itself for a one-level pantograph. */
static int frameLevel(const roPantographDef *p) { return p->levelCount > 1 ? 1 : 0; }

/* One model in its own world: stepper, vehicle, pantographs. */
typedef struct Model {
    dWorldID world;
    roStepper *st;
    roVehicle *veh;
    roPantograph *p[RS_PANTOGRAPHS_MAX];
    WireModel wire;
    double bodyZ0[RO_VEHICLE_BODY_COUNT];
    double headZ0[RS_PANTOGRAPHS_MAX], frameZ0[RS_PANTOGRAPHS_MAX];
} Model;

static void modelFree(Model *m) {
    roStepperDestroy(m->st);
    if (m->world) dWorldDestroy(m->world);
    memset(m, 0, sizeof *m);
}

/* Builds the model at speed v (0: the settling phase) and starts it. */
static int modelBuild(const rsScenario *sc, Shared *sh, rsCatenaryModel kind, double v, Model *m) {
    char err[RO_ERR_MAX];
    memset(m, 0, sizeof *m);
    m->world = dWorldCreate();
    dWorldSetGravity(m->world, 0, 0, -9.81);
    if (kind == RS_CATENARY_FLEXIBLE &&
        ancfCatenaryRestoreStatic(sh->cat, err, sizeof err) != ANCF_OK)
        return fail("[catenary] %s", err);
    roStatus s = roStepperCreate(m->world, kind == RS_CATENARY_FLEXIBLE ? sh->cat : NULL,
                                 &sc->stepper, &m->st, err, sizeof err);
    if (s != RO_OK) return fail("[solver] %s: %s", roStatusName(s), err);
    if (kind != RS_CATENARY_FLEXIBLE) {
        m->wire.sh = sh;
        m->wire.lumped = kind == RS_CATENARY_LUMPED;
        m->wire.count = sc->pantographs;
        for (int i = 0; i < sc->pantographs; i++) {
            m->wire.kc[i] = sc->pantograph[i].contact.stiffness;
            m->wire.r[i] = sc->pantograph[i].contact.wireRadius;
        }
        s = roStepperSetRigidWire(m->st, wireFn, &m->wire, err, sizeof err);
        if (s != RO_OK) return fail("%s: %s", roStatusName(s), err);
    }
    dBodyID roof = NULL;
    if (sc->run.vehicle) {
        roVehicleDef vd = rsScenarioVehicleDef(sc, sh->wheel, sh->rail, sh->track);
        vd.speed = v; /* 0 in the settling phase */
        s = roStepperAddVehicle(m->st, &vd, &m->veh, err, sizeof err);
        if (s != RO_OK) return fail("[vehicle] %s: %s", roStatusName(s), err);
        roof = roVehicleBody(m->veh, RO_VEHICLE_CAR_BODY);
    }
    for (int i = 0; i < sc->pantographs; i++) {
        roPantographDef pd = rsScenarioPantographDef(sc, i, roof);
        pd.speed = v; /* a carrier's: 0 in the settling phase */
        s = roStepperAddPantograph(m->st, &pd, &m->p[i], err, sizeof err);
        if (s != RO_OK) return fail("[pantograph%s] %s: %s", i ? "2" : "", roStatusName(s), err);
        m->wire.f0[i] = roPantographStaticForce(m->p[i]); /* the lumped wire's start */
    }
    if (kind == RS_CATENARY_LUMPED && !lumpedBuild(sh, m->wire.f0[0])) return 0;
    s = roStepperStart(m->st, err, sizeof err);
    if (s != RO_OK) return fail("start: %s: %s", roStatusName(s), err);
    for (int i = 0; i < sc->pantographs; i++) {
        roPantographState ps;
        roPantographGetState(m->p[i], &ps);
        m->headZ0[i] = ps.headHeight;
        m->frameZ0[i] = ps.levelHeight[frameLevel(&sc->pantograph[i])];
        m->wire.surfaceOffset[i] =
            ps.headHeight - dBodyGetPosition(roPantographBody(m->p[i], 0))[2];
        m->wire.p[i] = m->p[i];
    }
    if (m->veh) {
        roVehicleState vs;
        roVehicleGetState(m->veh, &vs);
        for (int b = 0; b < RO_VEHICLE_BODY_COUNT; b++)
            m->bodyZ0[b] = vs.body[b].position[2];
    }
    return 1;
}

/* One row of the record from the model's state. */
static void recordRow(const rsScenario *sc, const Shared *sh, Model *m, Run *r, double *row) {
    for (int c = 0; c < C_COUNT; c++)
        row[c] = NAN;
    row[C_T] = roStepperTime(m->st);
    const ancfMesh *mesh = ancfCatenaryMesh(sh->cat);
    for (int i = 0; i < sc->pantographs; i++) {
        roPantographState ps;
        roPantographGetState(m->p[i], &ps);
        double *p = row + C_PANTO0 + i * C_PANTO_COLS;
        p[0] = ps.x;
        p[1] = ps.contactForce;
        p[3] = ps.headHeight - m->headZ0[i];
        p[4] = ps.levelHeight[frameLevel(&sc->pantograph[i])] - m->frameZ0[i];
        p[5] = ps.wireHeight;
    }
    if (r->model == RS_CATENARY_FLEXIBLE) {
        for (int k = 0; k < sh->supports; k++) {
            double rr[2];
            if (ancfWireEval(mesh, sh->supportPt[k], rr, NULL, NULL, NULL, 0) == ANCF_OK)
                row[C_UPLIFT0 + k] = rr[1] - sh->supportZ0[k];
        }
    }
    if (!m->veh || row[C_T] <= 0.0) return; /* the wheels' states exist after a first step */
    roVehicleState vs;
    roVehicleGetState(m->veh, &vs);
    row[C_CAR_X] = vs.body[RO_VEHICLE_CAR_BODY].position[0];
    for (int b = 0; b < RO_VEHICLE_BODY_COUNT; b++)
        row[C_BODY0 + b] = vs.body[b].position[2] - m->bodyZ0[b];
    double yc = wrTrackGauge(sh->track) * 0.0; /* the design track's centre line is y = 0 */
    for (int w = 0; w < 4; w++) {
        const roVehicleBodyState *b = &vs.body[RO_VEHICLE_WHEELSET(w)];
        row[C_LAT0 + w] = b->position[1] - yc;
        if (fabs(row[C_LAT0 + w]) > r->maxLat) r->maxLat = fabs(row[C_LAT0 + w]);
    }
    row[C_ROLL] = vs.carBodyRoll;
    for (int w = 0; w < 8; w++) {
        const roWheelState *ws = &vs.wheel[w / 2][w % 2];
        double *q = row + C_WHEEL0 + w * C_WHEEL_COLS;
        q[0] = ws->Q;
        q[1] = ws->Y;
        const roWheelContact *pt = NULL;
        for (int k = 0; k < ws->n; k++)
            if (ws->pt[k].penetration > 0 && (!pt || ws->pt[k].normalForce > pt->normalForce))
                pt = &ws->pt[k];
        if (pt) {
            q[2] = pt->xi;
            q[3] = pt->eta;
            q[4] = pt->phi;
            q[5] = pt->railY;
        }
        if (ws->Q > r->maxQ) r->maxQ = ws->Q, r->maxQWheel = w;
        if (ws->Q < r->minQ) r->minQ = ws->Q;
        if (fabs(ws->Y) > r->maxY) r->maxY = fabs(ws->Y), r->maxYWheel = w;
        if (isfinite(ws->yq) && fabs(ws->yq) > r->maxYQ) r->maxYQ = fabs(ws->yq), r->maxYQWheel = w;
        r->flangeSamples += ws->flange;
    }
}

static const char *kWheelName[8] = {"ws0L", "ws0R", "ws1L", "ws1R", "ws2L", "ws2R", "ws3L", "ws3R"};

static int runSeriesInit(const rsScenario *sc, const Shared *sh, int flexible, Series *ts,
                         int rows) {
    if (!seriesInit(ts, C_COUNT, rows)) return fail("out of memory for %d rows", rows);
    seriesName(ts, C_T, "t_s");
    static const char *pc[C_PANTO_COLS] = {"head_x_m",  "force_raw_N", "force_filtered_N",
                                           "head_dz_m", "frame_dz_m",  "wire_z_m"};
    for (int i = 0; i < sc->pantographs; i++)
        for (int c = 0; c < C_PANTO_COLS; c++)
            seriesName(ts, C_PANTO0 + i * C_PANTO_COLS + c, "p%d_%s", i, pc[c]);
    /* the supports' uplifts of the flexible catenary (a column without a name is not written) */
    for (int k = 0; k < sh->supports && flexible; k++)
        seriesName(ts, C_UPLIFT0 + k, "uplift_support_x%.0f_m", sh->supportX[k]);
    if (!sc->run.vehicle) return 1;
    seriesName(ts, C_CAR_X, "car_body_x_m");
    static const char *bn[7] = {"car_body",  "bogie0",    "bogie1",   "wheelset0",
                                "wheelset1", "wheelset2", "wheelset3"};
    for (int b = 0; b < 7; b++)
        seriesName(ts, C_BODY0 + b, "%s_dz_m", bn[b]);
    for (int w = 0; w < 4; w++)
        seriesName(ts, C_LAT0 + w, "wheelset%d_y_m", w);
    seriesName(ts, C_ROLL, "car_body_roll_rad");
    static const char *wc[C_WHEEL_COLS] = {"Q_N", "Y_N", "xi_1", "eta_1", "phi_1pm", "rail_y_m"};
    for (int w = 0; w < 8; w++)
        for (int c = 0; c < C_WHEEL_COLS; c++)
            seriesName(ts, C_WHEEL0 + w * C_WHEEL_COLS + c, "%s_%s", kWheelName[w], wc[c]);
    return 1;
}

/* The progress line (a terminal only). */
typedef struct Progress {
    int on;
    double start, last;
    const char *what;
} Progress;

static void progressShow(Progress *p, double t, double tEnd, int final) {
    if (!p->on) return;
    double now = cliNow();
    if (!final && now - p->last < 0.25) return;
    p->last = now;
    double wall = now - p->start, rt = wall > 0 ? t / wall : 0.0;
    double left = rt > 0 ? (tEnd - t) / rt : 0.0;
    fprintf(stderr, "\rrailsim: %s t = %6.2f of %.2f s (%3.0f %%), %5.2fx real time, %4.0f s left ",
            p->what, t, tEnd, tEnd > 0 ? 100.0 * t / tEnd : 100.0, rt, left);
    if (final) fprintf(stderr, "\n");
    fflush(stderr);
}

/* The settling phase: the model at rest, the static force on the wire. */
static int runSettle(const rsScenario *sc, Shared *sh, Run *r, int progress) {
    Model m;
    if (!modelBuild(sc, sh, RS_CATENARY_FLEXIBLE, 0.0, &m)) {
        modelFree(&m);
        return 0;
    }
    double H = roStepperMacroStep(m.st);
    int steps = (int)ceil(sc->run.settleTime / H - 1e-9);
    int cols = 1 + 3 * sc->pantographs;
    if (!seriesInit(&r->settle, cols, steps + 1)) {
        modelFree(&m);
        return fail("out of memory");
    }
    seriesName(&r->settle, 0, "t_s");
    for (int i = 0; i < sc->pantographs; i++) {
        seriesName(&r->settle, 1 + 3 * i, "p%d_force_N", i);
        seriesName(&r->settle, 2 + 3 * i, "p%d_head_dz_m", i);
        seriesName(&r->settle, 3 + 3 * i, "p%d_frame_dz_m", i);
    }
    Progress pr = {progress, cliNow(), 0.0, "settling"};
    char err[RO_ERR_MAX];
    int ok = 1;
    for (int k = 0; k <= steps && ok && !gStop; k++) {
        if (k > 0) {
            roStatus s = roStepperStep(m.st, err, sizeof err);
            if (s != RO_OK) ok = fail("settling: %s: %s", roStatusName(s), err);
        }
        double *row = seriesRow(&r->settle, k);
        row[0] = roStepperTime(m.st);
        for (int i = 0; i < sc->pantographs && ok; i++) {
            roPantographState ps;
            roPantographGetState(m.p[i], &ps);
            row[1 + 3 * i] = k == 0 ? roPantographStaticForce(m.p[i]) : ps.contactForce;
            row[2 + 3 * i] = ps.headHeight - m.headZ0[i];
            row[3 + 3 * i] = ps.levelHeight[frameLevel(&sc->pantograph[i])] - m.frameZ0[i];
        }
        if (ok) r->settle.rows = k + 1;
        progressShow(&pr, row[0], steps * H, 0);
    }
    progressShow(&pr, r->settle.rows ? seriesAt(&r->settle, r->settle.rows - 1, 0) : 0, steps * H,
                 1);
    double drift = 0.0;
    for (int k = 0; k < r->settle.rows; k++)
        drift = fmax(drift, fabs(seriesAt(&r->settle, k, 1) - seriesAt(&r->settle, 0, 1)));
    r->settleDrift = drift;
    modelFree(&m);
    return ok;
}

/* The run of one catenary model.  1 when it ran to the end or was stopped by a signal
 * (r->partial), 0 on a failure (printed; r->partial, what was recorded is kept). */
static int runModel(const rsScenario *sc, Shared *sh, rsCatenaryModel kind, Run *r, int progress) {
    char err[RO_ERR_MAX];
    r->model = kind;
    r->minQ = INFINITY;
    Model m;
    if (!modelBuild(sc, sh, kind, sc->run.speed, &m)) {
        modelFree(&m);
        return 0;
    }
    double H = roStepperMacroStep(m.st), v = sc->run.speed;
    /* the head from the first support to the run's end: run.length (validated to fit) */
    int steps = (int)ceil(sc->run.length / (v * H) - 1e-9);
    if (steps < 1) steps = 1;
    r->steps = steps + 1;
    if (!runSeriesInit(sc, sh, kind == RS_CATENARY_FLEXIBLE, &r->ts, r->steps)) {
        modelFree(&m);
        return 0;
    }
    for (int i = 0; i < sc->pantographs; i++)
        r->staticForce[i] = roPantographStaticForce(m.p[i]);
    char what[48];
    snprintf(what, sizeof what, "%s run", kModelName[kind]);
    Progress pr = {progress, cliNow(), 0.0, what};
    double t0 = cliNow();
    int ok = 1;
    for (int k = 0; k <= steps; k++) {
        if (gStop) {
            snprintf(r->stopped, sizeof r->stopped, "stopped by signal %d at t = %.3f s",
                     (int)gStop, roStepperTime(m.st));
            r->partial = 1;
            break;
        }
        if (k > 0) {
            roStatus s = roStepperStep(m.st, err, sizeof err);
            if (s != RO_OK) {
                snprintf(r->stopped, sizeof r->stopped, "%s: %s", roStatusName(s), err);
                fail("%s run: %s", kModelName[kind], r->stopped);
                r->partial = 1;
                ok = 0;
                break;
            }
        }
        recordRow(sc, sh, &m, r, seriesRow(&r->ts, k));
        r->ts.rows = k + 1;
        progressShow(&pr, roStepperTime(m.st), steps * H, 0);
    }
    progressShow(&pr, roStepperTime(m.st), steps * H, 1);
    r->wall = cliNow() - t0;
    roStepperTimings(m.st, &r->tCat, &r->tOde, &r->tCoupling);
    roStepperProducerTimings(m.st, &r->tPanto, &r->tWheelRail, &r->tSusp, &r->tOther);
    modelFree(&m);
    /* the statistics of each pantograph over the section (filtered force into the record) */
    int n = r->ts.rows;
    double *x = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    double *f = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    double *ff = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1));
    double *up = malloc(sizeof(double) * (size_t)(n > 0 ? n : 1) * SECTION_SUPPORTS_MAX);
    if (!x || !f || !ff || !up) {
        free(x), free(f), free(ff), free(up);
        return fail("out of memory");
    }
    r->haveStats = 0;
    for (int i = 0; i < sc->pantographs && n > 1; i++) {
        int c0 = C_PANTO0 + i * C_PANTO_COLS;
        for (int k = 0; k < n; k++) {
            x[k] = seriesAt(&r->ts, k, c0);
            f[k] = seriesAt(&r->ts, k, c0 + 1);
            for (int s = 0; s < sh->supports; s++)
                up[s * n + k] = seriesAt(&r->ts, k, C_UPLIFT0 + s);
        }
        roStatsDef sd = rsScenarioStatsDef(sc);
        int flex = kind == RS_CATENARY_FLEXIBLE;
        roStatus s =
            roContactStatistics(&sd, x, f, n, flex ? sh->supportX : NULL, flex ? up : NULL,
                                flex ? sh->supports : 0, &r->stats[i], ff, err, sizeof err);
        if (s != RO_OK) {
            if (!r->partial)
                fail("%s run: statistics: %s: %s", kModelName[kind], roStatusName(s), err);
            break;
        }
        for (int k = 0; k < n; k++)
            seriesRow(&r->ts, k)[c0 + 2] = ff[k];
        r->haveStats = i + 1;
    }
    free(x), free(f), free(ff), free(up);
    return ok;
}

/* --- outputs ---------------------------------------------------------------------------- */

enum {
    F_JSON,
    F_INI,
    F_TS_FLEX,
    F_TS_RIGID,
    F_TS_LUMPED,
    F_SETTLE,
    F_STATS,
    F_PLOT_SCRIPT,
    F_FIG9,
    F_FIG10,
    F_FIG11,
    F_WHEELRAIL,
    F_COMPARE,
    F_COUNT
};
static const char *const kFileName[F_COUNT] = {"scenario.json",
                                               "scenario.ini",
                                               "timeseries.csv",
                                               "timeseries_rigid.csv",
                                               "timeseries_lumped.csv",
                                               "settle.csv",
                                               "statistics.csv",
                                               "plots.gp",
                                               "fig9_settle.png",
                                               "fig10_vertical.png",
                                               "fig11_contact_force.png",
                                               "wheel_rail_forces.png",
                                               "compare_contact_force.png"};
static int isRunFile(const char *name) {
    for (int i = 0; i < F_COUNT; i++)
        if (!strcmp(name, kFileName[i])) return 1;
    return 0;
}
static cliRunFolder gRun;

/* Writes the named columns of every stride-th row (stride >= 1: [output] sample_rate). */
static int writeSeries(const Series *s, int file, int stride) {
    FILE *f = cliRunFolderOpen(&gRun, file);
    if (!f) return 0;
    for (int c = 0, w = 0; c < s->cols; c++)
        if (s->name[c]) fprintf(f, "%s%s", w++ ? "," : "", s->name[c]);
    fprintf(f, "\n");
    for (int r = 0; r < s->rows; r += stride) {
        for (int c = 0, w = 0; c < s->cols; c++) {
            if (!s->name[c]) continue;
            double v = seriesAt(s, r, c);
            if (w++) fputc(',', f);
            if (isfinite(v))
                fprintf(f, "%.9g", v);
            else
                fputs("nan", f);
        }
        fputc('\n', f);
    }
    return cliRunFolderClose(&gRun, f, file);
}

/* Statistics rows of the runs: one per run and pantograph. */
static int writeStatistics(const rsScenario *sc, const Run *runs, int count) {
    FILE *f = cliRunFolderOpen(&gRun, F_STATS);
    if (!f) return 0;
    fprintf(f, "catenary,pantograph,speed_kmh,samples,mean_N,sigma_N,stat_max_N,stat_min_N,"
               "actual_max_N,actual_min_N,max_support_uplift_m,loss_of_contact_1\n");
    for (int k = 0; k < count; k++)
        for (int i = 0; i < runs[k].haveStats; i++) {
            const roContactStats *s = &runs[k].stats[i];
            fprintf(f, "%s,%d,%.6g,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.9g,%.6g\n",
                    kModelName[runs[k].model], i, sc->run.speed * 3.6, s->samples, s->mean,
                    s->sigma, s->statMax, s->statMin, s->actualMax, s->actualMin,
                    s->maxSupportUplift, s->lossShare);
        }
    return cliRunFolderClose(&gRun, f, F_STATS);
}

/* The scenario's keys as JSON (the dump read back with inih: one object per section). */
static int jsonKey(void *user, const char *section, const char *name, const char *value) {
    cJSON *root = user;
    cJSON *sec = cJSON_GetObjectItemCaseSensitive(root, section);
    if (!sec) sec = cJSON_AddObjectToObject(root, section);
    if (!sec) return 0;
    char *end;
    errno = 0;
    double d = strtod(value, &end);
    if (*value && !*end && !errno && isfinite(d))
        cJSON_AddNumberToObject(sec, name, d);
    else
        cJSON_AddStringToObject(sec, name, value);
    return 1;
}

static cJSON *statsJson(const roContactStats *s) {
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "samples", s->samples);
    cJSON_AddNumberToObject(o, "mean_N", s->mean);
    cJSON_AddNumberToObject(o, "sigma_N", s->sigma);
    cJSON_AddNumberToObject(o, "stat_max_N", s->statMax);
    cJSON_AddNumberToObject(o, "stat_min_N", s->statMin);
    cJSON_AddNumberToObject(o, "actual_max_N", s->actualMax);
    cJSON_AddNumberToObject(o, "actual_min_N", s->actualMin);
    if (isfinite(s->maxSupportUplift))
        cJSON_AddNumberToObject(o, "max_support_uplift_m", s->maxSupportUplift);
    cJSON_AddNumberToObject(o, "loss_of_contact", s->lossShare);
    return o;
}

static long peakMemoryKb(void) {
    struct rusage u;
    return getrusage(RUSAGE_SELF, &u) == 0 ? u.ru_maxrss : -1;
}

static int writeJson(const rsScenario *sc, const Shared *shared, const Run *runs, int count,
                     int argc, char **argv, const char *status) {
    cJSON *root = cJSON_CreateObject();
    if (!root) return fail("out of memory");
    cJSON_AddStringToObject(root, "program", "railsim");
    cJSON_AddStringToObject(root, "status", status);
    cJSON *ver = cJSON_AddObjectToObject(root, "versions");
    cJSON_AddStringToObject(ver, "railode", roVersion());
    cJSON_AddStringToObject(ver, "source_revision", RAILSIM_REVISION);
    char odeConf[256];
    snprintf(odeConf, sizeof odeConf, "%s", dGetConfiguration());
    cJSON_AddStringToObject(ver, "ode_configuration", odeConf);
    cJSON_AddStringToObject(ver, "cjson", cJSON_Version());
    cJSON_AddStringToObject(ver, "compiler", __VERSION__);
    char when[64];
    time_t now = time(NULL);
    strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
    cJSON_AddStringToObject(root, "date", when);
    cJSON *cmd = cJSON_AddArrayToObject(root, "command");
    for (int i = 0; i < argc; i++)
        cJSON_AddItemToArray(cmd, cJSON_CreateString(argv[i]));
    cJSON_AddStringToObject(root, "scenario", sc->name);
    cJSON_AddNumberToObject(root, "irregularity_seed", (double)sc->irregularity.def.seed);
    /* the resolved parameters: the dump read back */
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (mem) {
        rsScenarioDump(sc, mem);
        fclose(mem);
        cJSON *par = cJSON_AddObjectToObject(root, "parameters");
        if (text && ini_parse_string(text, jsonKey, par) != 0)
            fprintf(stderr, "railsim: warning: the resolved scenario did not read back whole\n");
        free(text);
    }
    cJSON *arr = cJSON_AddArrayToObject(root, "runs");
    for (int k = 0; k < count; k++) {
        const Run *r = &runs[k];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddItemToArray(arr, o);
        cJSON_AddStringToObject(o, "catenary", kModelName[r->model]);
        cJSON_AddStringToObject(o, "status", r->partial ? "partial" : "complete");
        if (r->stopped[0]) cJSON_AddStringToObject(o, "stopped", r->stopped);
        cJSON_AddNumberToObject(o, "samples", r->ts.rows);
        double tSim = r->ts.rows ? seriesAt(&r->ts, r->ts.rows - 1, C_T) : 0.0;
        cJSON_AddNumberToObject(o, "simulated_s", tSim);
        cJSON_AddNumberToObject(o, "wall_s", r->wall);
        cJSON_AddNumberToObject(o, "real_time_factor", r->wall > 0 ? tSim / r->wall : 0);
        cJSON *sh = cJSON_AddObjectToObject(o, "wall_shares");
        double tot = r->wall > 0 ? r->wall : 1;
        cJSON_AddNumberToObject(sh, "catenary", r->tCat / tot);
        cJSON_AddNumberToObject(sh, "ode_step", r->tOde / tot);
        cJSON_AddNumberToObject(sh, "pantograph", r->tPanto / tot);
        cJSON_AddNumberToObject(sh, "wheel_rail", r->tWheelRail / tot);
        cJSON_AddNumberToObject(sh, "suspension", r->tSusp / tot);
        cJSON *ps = cJSON_AddArrayToObject(o, "pantographs");
        for (int i = 0; i < r->haveStats; i++) {
            cJSON *p = statsJson(&r->stats[i]);
            cJSON_AddNumberToObject(p, "static_force_N", r->staticForce[i]);
            cJSON_AddItemToArray(ps, p);
        }
        if (sc->run.vehicle && r->ts.rows > 0) {
            cJSON *w = cJSON_AddObjectToObject(o, "wheel_rail");
            cJSON_AddNumberToObject(w, "max_Q_N", r->maxQ);
            cJSON_AddStringToObject(w, "max_Q_wheel", kWheelName[r->maxQWheel]);
            cJSON_AddNumberToObject(w, "min_Q_N", r->minQ);
            cJSON_AddNumberToObject(w, "max_abs_Y_N", r->maxY);
            cJSON_AddNumberToObject(w, "max_abs_YQ", r->maxYQ);
            cJSON_AddNumberToObject(w, "max_abs_wheelset_y_m", r->maxLat);
            cJSON_AddNumberToObject(w, "flange_contact_samples", (double)r->flangeSamples);
        }
        if (r->settle.rows) cJSON_AddNumberToObject(o, "settle_force_drift_N", r->settleDrift);
    }
    if (shared->lumpedK) {
        double lo, hi;
        lumpedRange(shared, &lo, &hi);
        cJSON *l = cJSON_AddObjectToObject(root, "lumped_catenary");
        cJSON_AddNumberToObject(l, "stiffness_min_N_per_m", lo);
        cJSON_AddNumberToObject(l, "stiffness_max_N_per_m", hi);
        cJSON_AddNumberToObject(l, "sampling_m", LUMPED_DX);
    }
    cJSON_AddNumberToObject(root, "peak_memory_kB", (double)peakMemoryKb());
    char *out = cJSON_Print(root);
    cJSON_Delete(root);
    if (!out) return fail("out of memory");
    FILE *f = cliRunFolderOpen(&gRun, F_JSON);
    if (f) {
        fputs(out, f);
        fputc('\n', f);
    }
    free(out);
    return f && cliRunFolderClose(&gRun, f, F_JSON);
}

static int writeIni(const rsScenario *sc) {
    FILE *f = cliRunFolderOpen(&gRun, F_INI);
    if (!f) return 0;
    rsScenarioDump(sc, f);
    return cliRunFolderClose(&gRun, f, F_INI);
}

/* The plots: one gnuplot script in the folder, run there (quietly skipped without gnuplot). */
static int writePlots(const rsScenario *sc, const Run *runs, int count) {
    FILE *g = cliRunFolderOpen(&gRun, F_PLOT_SCRIPT);
    if (!g) return 0;
    /* gnuplot's 1-based columns of the written CSV (the record's unnamed columns are not
     * written); the pantographs' columns come first, alike in every run's file */
    const Series *ts = &runs[0].ts;
    const char *file = kFileName[F_TS_FLEX + runs[0].model];
#define COL(c) seriesCsvColumn(ts, (c))
    int hx = COL(C_PANTO0);
    fprintf(
        g,
        "# railsim's plots: gnuplot plots.gp in the run folder redraws them\n"
        "set datafile separator ','\nset datafile missing 'nan'\nset grid\n"
        "set terminal pngcairo size 1100,650 noenhanced\nset key outside top center horizontal\n");
    if (runs[0].settle.rows) {
        fprintf(g,
                "set output '%s'\nset title \"Settling at rest (the seed's Fig. 9): contact "
                "force under the static uplift force\"\nset xlabel 't [s]'\nset ylabel 'contact "
                "force [N]'\n"
                "plot 'settle.csv' using 1:2 with lines lw 2 title 'pantograph 0'\n",
                kFileName[F_FIG9]);
    }
    fprintf(g,
            "set output '%s'\nset title \"Vertical displacements (the seed's Fig. 10)\"\n"
            "set xlabel 'head position along the track [m]'\nset ylabel 'displacement [mm]'\n",
            kFileName[F_FIG10]);
    if (sc->run.vehicle)
        fprintf(g,
                "plot '%s' using %d:($%d*1000) with lines title 'wheelset 0', "
                "'' using %d:($%d*1000) with lines title 'bogie 0', "
                "'' using %d:($%d*1000) with lines title 'collector head'\n",
                file, hx, COL(C_BODY0 + 3), hx, COL(C_BODY0 + 1), hx, COL(C_PANTO0 + 3));
    else
        fprintf(g, "plot '%s' using %d:($%d*1000) with lines title 'collector head'\n", file, hx,
                COL(C_PANTO0 + 3));
    fprintf(g,
            "set output '%s'\nset title \"Contact force (the seed's Fig. 11)\"\n"
            "set ylabel 'contact force [N]'\n"
            "plot '%s' using %d:%d with lines lc rgb '#b0b0b0' title 'raw', "
            "'' using %d:%d with lines lw 2 lc rgb '#1060c0' title 'filtered'\n",
            kFileName[F_FIG11], file, hx, COL(C_PANTO0 + 1), hx, COL(C_PANTO0 + 2));
    if (sc->run.vehicle)
        fprintf(g,
                "set output '%s'\nset title 'Wheel-rail forces of wheelset 0'\n"
                "set ylabel 'force [kN]'\n"
                "plot '%s' using %d:($%d/1000) with lines title 'Q left', "
                "'' using %d:($%d/1000) with lines title 'Q right', "
                "'' using %d:($%d/1000) with lines title 'Y left', "
                "'' using %d:($%d/1000) with lines title 'Y right'\n",
                kFileName[F_WHEELRAIL], file, hx, COL(C_WHEEL0), hx, COL(C_WHEEL0 + C_WHEEL_COLS),
                hx, COL(C_WHEEL0 + 1), hx, COL(C_WHEEL0 + C_WHEEL_COLS + 1));
    if (count > 1) {
        fprintf(g,
                "set output '%s'\nset title 'Filtered contact force: flexible, rigid and "
                "lumped catenary'\nset ylabel 'contact force [N]'\nplot ",
                kFileName[F_COMPARE]);
        for (int k = 0; k < count; k++)
            fprintf(g, "%s'%s' using %d:%d with lines lw %d title '%s'", k ? ", " : "",
                    kFileName[F_TS_FLEX + runs[k].model], seriesCsvColumn(&runs[k].ts, C_PANTO0),
                    seriesCsvColumn(&runs[k].ts, C_PANTO0 + 2), k ? 1 : 2,
                    kModelName[runs[k].model]);
        fprintf(g, "\n");
    }
#undef COL
    if (!cliRunFolderClose(&gRun, g, F_PLOT_SCRIPT)) return 0;
    if (!sc->output.plots) return 1;
    if (!cliOnPath("gnuplot")) {
        fprintf(stderr, "railsim: gnuplot is not installed: no plots (the CSV files and "
                        "plots.gp are written; apt-get install gnuplot-nox)\n");
        return 1;
    }
    if (!cliRunGnuplot(gRun.tmp, kFileName[F_PLOT_SCRIPT]))
        fprintf(stderr, "railsim: gnuplot failed: the plots may be missing (plots.gp is in the "
                        "folder)\n");
    return 1;
}

/* --- the tables ------------------------------------------------------------------------- */

/* The seed's Table 2 at 250 km/h (vehicle.md, en50318.md) and EN 50318's ranges. */
static void printTables(const rsScenario *sc, const Shared *sh, const Run *runs, int count) {
    printf("railsim: %s, %.1f km/h, %d pantograph%s, %s\n", sc->name, sc->run.speed * 3.6,
           sc->pantographs, sc->pantographs > 1 ? "s" : "",
           sc->run.vehicle ? "on the vehicle's roof" : "on carriers (no vehicle)");
    printf("\ncontact force in the analysis section (track x = %.0f .. %.0f m)\n",
           sc->stats.sectionStart, sc->stats.sectionEnd);
    printf("%-9s %-3s %9s %9s %10s %10s %10s %10s %10s %8s\n", "catenary", "p", "Fm [N]",
           "sigma [N]", "Fm+3s [N]", "Fm-3s [N]", "max [N]", "min [N]", "uplift[mm]", "loss [%]");
    for (int k = 0; k < count; k++)
        for (int i = 0; i < runs[k].haveStats; i++) {
            const roContactStats *s = &runs[k].stats[i];
            printf("%-9s %-3d %9.2f %9.2f %10.2f %10.2f %10.2f %10.2f %10.2f %8.2f\n",
                   kModelName[runs[k].model], i, s->mean, s->sigma, s->statMax, s->statMin,
                   s->actualMax, s->actualMin, s->maxSupportUplift * 1e3, 100.0 * s->lossShare);
        }
    if (fabs(sc->run.speed * 3.6 - 250.0) < 1e-6 && runs[0].haveStats)
        printf("%-9s %-3s %9.2f %9.2f %10s %10s %10.2f %10.2f   (the seed's Table 2, 250 km/h)\n",
               "seed", "", 113.54, 27.32, "", "", 197.73, 47.36);
    if (sc->run.vehicle)
        for (int k = 0; k < count; k++) {
            const Run *r = &runs[k];
            if (!r->ts.rows) continue;
            printf("\nwheel-rail (%s run): largest Q %.1f kN (%s), smallest Q %.1f kN, largest |Y| "
                   "%.1f kN (%s), largest |Y/Q| %.3f (%s), wheelset lateral excursion %.2f mm, "
                   "flange contact in %ld wheel samples\n",
                   kModelName[r->model], r->maxQ / 1e3, kWheelName[r->maxQWheel], r->minQ / 1e3,
                   r->maxY / 1e3, kWheelName[r->maxYWheel], r->maxYQ, kWheelName[r->maxYQWheel],
                   r->maxLat * 1e3, r->flangeSamples);
        }
    for (int k = 0; k < count; k++) {
        const Run *r = &runs[k];
        double tSim = r->ts.rows ? seriesAt(&r->ts, r->ts.rows - 1, C_T) : 0.0;
        double tot = r->wall > 0 ? r->wall : 1;
        printf(
            "%s run: %.3f s simulated in %.2f s wall, %.2fx real time; shares: catenary %.1f %%, "
            "wheel-rail %.1f %%, suspension %.1f %%, pantograph %.1f %%, dWorldStep %.1f %%%s%s\n",
            kModelName[r->model], tSim, r->wall, r->wall > 0 ? tSim / r->wall : 0.0,
            100 * r->tCat / tot, 100 * r->tWheelRail / tot, 100 * r->tSusp / tot,
            100 * r->tPanto / tot, 100 * r->tOde / tot, r->stopped[0] ? "; " : "", r->stopped);
    }
    if (sh->lumpedK) {
        double lo, hi;
        lumpedRange(sh, &lo, &hi);
        printf("lumped catenary: stiffness %.0f .. %.0f N/m along the span (static elasticity "
               "%.3f .. %.3f mm/N, every %.1f m of span %d)\n",
               lo, hi, 1e3 / hi, 1e3 / lo, LUMPED_DX, sh->lumpedSpanIndex);
    }
    if (runs[0].settle.rows)
        printf(
            "settling at rest %.2f s: the contact force stays within %.3g N of the static %.2f N\n",
            seriesAt(&runs[0].settle, runs[0].settle.rows - 1, 0), runs[0].settleDrift,
            seriesAt(&runs[0].settle, 0, 1));
    printf("peak memory %.1f MB\n", peakMemoryKb() / 1024.0);
}

/* --- main ------------------------------------------------------------------------------- */

int main(int argc, char **argv) {
    char err[RS_ERR_MAX];
    const char *file = NULL;
    /* the scenario file: the first argument when it is not an option */
    char **args = argv;
    int nargs = argc;
    if (argc > 1 && argv[1][0] != '-') {
        file = argv[1];
        args = malloc(sizeof(char *) * (size_t)argc);
        if (!args) return fail("out of memory"), CLI_EXIT_FAILED;
        args[0] = argv[0];
        for (int i = 2; i < argc; i++)
            args[i - 1] = argv[i];
        args[argc - 1] = NULL;
        nargs = argc - 1;
    }
    cliParser p;
    cliParserInit(&p, "railsim", usage, kOptions, O_COUNT, nargs, args);
    const char *preset = NULL, *out = NULL;
    const char *sets[64];
    int nsets = 0, dump = 0, list = 0, compare = 0, force = 0, quiet = 0;
    const char *val;
    for (int o; (o = cliParserNext(&p, &val)) != CLI_END;) {
        if (o < 0) return cliExitCode(o);
        switch (o) {
        case O_PRESET:
            preset = val;
            break;
        case O_SET:
            if (nsets == 64) return cliUsageError(&p, "--set is given more than 64 times");
            sets[nsets++] = val;
            break;
        case O_DUMP:
            dump = 1;
            break;
        case O_LIST:
            list = 1;
            break;
        case O_COMPARE:
            compare = 1;
            break;
        case O_OUT:
            if (cliControlCharacter(val) >= 0)
                return cliUsageError(&p, "--out holds a control character");
            out = val;
            break;
        case O_FORCE:
            force = 1;
            break;
        case O_QUIET:
            quiet = 1;
            break;
        }
    }
    if (list) {
        for (int i = 0; i < rsPresetCount(); i++)
            printf("%-20s %s\n", rsPresetName(i), rsPresetSummary(i));
        return cliFinishOutput("railsim", CLI_EXIT_OK);
    }
    static rsScenario sc;
    rsScenarioDefault(&sc);
    if (preset && !rsScenarioPreset(&sc, preset, err, sizeof err))
        return cliUsageError(&p, "--preset: %s", err);
    if (file && !rsScenarioLoad(&sc, file, err, sizeof err)) {
        fprintf(stderr, "railsim: %s\n", err);
        return CLI_EXIT_USAGE;
    }
    for (int i = 0; i < nsets; i++)
        if (!rsScenarioSet(&sc, sets[i], err, sizeof err))
            return cliUsageError(&p, "--set %s: %s", sets[i], err);
    if (compare) sc.run.compare = 1;
    if (!rsScenarioValidate(&sc, err, sizeof err)) {
        fprintf(stderr, "railsim: %s%s%s\n", file ? file : "", file ? ": " : "", err);
        return CLI_EXIT_USAGE;
    }
    if (dump) {
        rsScenarioDump(&sc, stdout);
        return cliFinishOutput("railsim", CLI_EXIT_OK);
    }
    /* the lumped catenary solves its spring with the penalty contact's (the header) */
    int lumped = sc.run.compare || sc.run.catenaryModel == RS_CATENARY_LUMPED;
    for (int i = 0; lumped && i < sc.pantographs; i++)
        if (sc.pantograph[i].contact.mode != RO_CONTACT_PENALTY ||
            sc.pantograph[i].contact.damping != 0.0) {
            fprintf(stderr,
                    "railsim: [%s] contact_mode, contact_damping: the lumped catenary (%s) "
                    "needs the penalty contact without damping (its wire point follows the "
                    "head through the two springs in series)\n",
                    i ? "pantograph2" : "pantograph",
                    sc.run.compare ? "run.compare" : "run.catenary_model = lumped");
            return CLI_EXIT_USAGE;
        }
    if (sc.run.compare && sc.run.catenaryModel != RS_CATENARY_FLEXIBLE)
        return cliUsageError(&p, "run.compare = 1 runs all three catenary models: leave "
                                 "run.catenary_model flexible");
    /* the run folder (a new one; an existing --out only with --force, after the run) */
    const char *names[F_COUNT];
    for (int i = 0; i < F_COUNT; i++)
        names[i] = kFileName[i];
    const char *folder = out ? out : (sc.output.folder[0] ? sc.output.folder : NULL);
    /* what every run shares, with the cross-checks that need the catenary's geometry: a
     * bad scenario stops here, before a folder is made */
    dInitODE2(0);
    Shared sh;
    if (!sharedBuild(&sc, &sh)) {
        sharedFree(&sh);
        dCloseODE();
        return CLI_EXIT_USAGE;
    }
    int rc = cliRunFolderPrepare(&gRun, "railsim", folder, force, names, F_COUNT, isRunFile);
    if (rc >= 0) {
        sharedFree(&sh);
        dCloseODE();
        return rc;
    }
    /* a signal now stops the run and keeps what was computed (marked partial) */
    cliCleanupForget();
    catchSignals();
    int progress = !quiet && sc.output.progress && isatty(STDERR_FILENO);
    Run runs[3];
    memset(runs, 0, sizeof runs);
    int count = 0, ok = 1;
    if (ok && sc.run.settleTime > 0 && sc.run.catenaryModel == RS_CATENARY_FLEXIBLE)
        ok = runSettle(&sc, &sh, &runs[0], progress) || gStop;
    rsCatenaryModel order[3] = {sc.run.catenaryModel, RS_CATENARY_RIGID, RS_CATENARY_LUMPED};
    int wanted = sc.run.compare ? 3 : 1;
    for (int k = 0; ok && k < wanted && !gStop; k++) {
        ok = runModel(&sc, &sh, order[k], &runs[k], progress);
        count = k + 1;
    }
    int partial = gStop != 0 || !ok;
    for (int k = 0; k < count; k++)
        partial |= runs[k].partial;
    if (count > 0) printTables(&sc, &sh, runs, count);
    int wrote = 1;
    if (count > 0 || runs[0].settle.rows) {
        wrote &= writeIni(&sc);
        /* the CSV rows at [output] sample_rate (the statistics use every macro step) */
        int stride = (int)lround(1.0 / (sc.stepper.catenary.h * sc.output.sampleRate));
        if (stride < 1) stride = 1;
        for (int k = 0; k < count; k++)
            wrote &= writeSeries(&runs[k].ts, F_TS_FLEX + runs[k].model, stride);
        if (runs[0].settle.rows) wrote &= writeSeries(&runs[0].settle, F_SETTLE, stride);
        wrote &= writeStatistics(&sc, runs, count);
        if (count > 0) wrote &= writePlots(&sc, runs, count); /* nothing to plot without a run */
        wrote &= writeJson(&sc, &sh, runs, count, argc, argv, partial ? "partial" : "complete");
    }
    for (int k = 0; k < 3; k++)
        seriesFree(&runs[k].ts), seriesFree(&runs[k].settle);
    sharedFree(&sh);
    dCloseODE();
    if (args != argv) free(args);
    if (!partial && wrote) {
        if (!cliRunFolderCommit(&gRun, force)) return cliFinishOutput("railsim", CLI_EXIT_FAILED);
        printf("railsim: results in %s\n", gRun.dir);
        return cliFinishOutput("railsim", CLI_EXIT_OK);
    }
    if (count == 0 && !runs[0].settle.rows) { /* nothing computed: no folder */
        rmdir(gRun.tmp);
        return cliFinishOutput("railsim", gStop ? 128 + (int)gStop : CLI_EXIT_FAILED);
    }
    /* partial: DIR-partial (never over an earlier run) */
    char dest[CLI_PATH_SIZE + 16];
    snprintf(dest, sizeof dest, "%s-partial", gRun.dir);
    struct stat stt;
    if (stat(dest, &stt) != 0 && rename(gRun.tmp, dest) == 0)
        fprintf(stderr,
                "railsim: the run did not complete; what was computed is in %s "
                "(marked partial in scenario.json)\n",
                dest);
    else
        fprintf(stderr, "railsim: the run did not complete; what was computed is in %s\n",
                gRun.tmp);
    return cliFinishOutput("railsim", gStop ? 128 + (int)gStop : CLI_EXIT_FAILED);
}
