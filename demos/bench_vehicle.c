/* bench_vehicle.c - cost of the vehicle alone on its track, and its critical speed.
 *
 * The run (default): the vehicle of a preset (Manchester benchmark vehicle 1 by default,
 * railode.h roDefaultVehicleDef; the seed paper's, roSeedVehicleDef, rolls over in 3-D and
 * stops at 499 m of this run, exit 1) on straight track with a synthesised irregularity (the German
 * high-speed spectrum, low level, seed 1: wr_track.h) over 600 m at 250 km/h (the seed's
 * integrated run, vehicle.md), with the stepper's defaults (1 ms macro steps of 10 ODE
 * sub-steps) and the fast contact evaluation.  Prints the wall time, the real-time factor
 * (simulated / wall time; > 1 is faster than real time), the same on the process's CPU time
 * (the cost on one core, without the waits for a core of a shared machine) and the shares of the
 * wheel-rail contacts, the suspension, dWorldStep and the rest; the vertical displacements of
 * wheelset 0, bogie 0 and the car body from their static heights (the seed's Fig. 10), the
 * largest wheel forces and the wheelsets' lateral excursion; then the cost per wheel and
 * sub-step of the fast contact evaluation and of the full search side by side: two copies
 * of the run, one with each (roWheelsetDef.fastContact), stepped in alternating blocks of
 * 50 macro steps so that both meet the same load of a shared machine.
 *
 * --critical-speed [--method sweep]: the critical speed of the preset on perfect straight track by
 * a speed sweep with a decay criterion (the method is printed with the result): at each speed the
 * vehicle runs `duration` seconds after a lateral shift of 2 mm of the leading wheelset; it
 * is stable at that speed when the largest |y| of that wheelset over the last second is
 * below half its largest |y| over the first second (a disturbance that decays), unstable
 * otherwise (it grows, or settles on a limit cycle).  The sweep steps up from --from-kmh by
 * --step-kmh to the first unstable speed, then bisects between it and the last stable one
 * down to --resolution-kmh.  --method falling: the nonlinear critical speed, where a limit
 * cycle dies as the speed falls slowly from --from-kmh (roVehicleSetSpeed each macro step):
 * with S1002 on 60E1 the hunting bifurcation is subcritical, so a cycle lives below the speed
 * at which a small disturbance first grows.
 *
 *   bench_vehicle [--preset manchester|seed] [--speed-kmh V] [--length M]
 *                 [--irregularity none|low|high] [--seed N] [--sub-steps N]
 *                 [--compare-steps N] [--anti-roll-stiffness NM/RAD]
 *   bench_vehicle --critical-speed [--preset ...] [--from-kmh V] [--step-kmh V]
 *                 [--resolution-kmh V] [--duration S] [--sub-steps N]
 *   bench_vehicle --critical-speed --method falling [--from-kmh V] [--rate-kmh-s R]
 *                                                                       (see --help)
 *
 * Timings are of this machine and this build; compare runs on the same machine. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli.h"
#include "railode.h"

#define BLOCK 50         /* macro steps per block of the fast / full alternation */
#define SHIFT 2e-3       /* lateral disturbance of the leading wheelset [m] (issue: 2 mm) */
#define DECAY 0.5        /* stable: last second's peak below DECAY x the first second's */
#define MAX_KMH 500.0    /* bound of the speeds */
#define FADE_GAP 1.0     /* the irregularity's fade-in starts this far ahead of wheelset 0 [m] */
#define FADE_LENGTH 50.0 /* and is complete after [m] (wr_track.h: beyond the 1..30 m band) */

enum {
    O_PRESET,
    O_SPEED,
    O_LENGTH,
    O_IRREGULARITY,
    O_SEED,
    O_SUB_STEPS,
    O_COMPARE_STEPS,
    O_ANTI_ROLL,
    O_PRIMARY_SPACING,
    O_SECONDARY_SPACING,
    O_CRITICAL,
    O_FROM,
    O_STEP,
    O_RESOLUTION,
    O_DURATION,
    O_METHOD,
    O_RATE,
    O_COUNT
};
static const cliOption kOptions[O_COUNT] = {{"preset", 1},
                                            {"speed-kmh", 1},
                                            {"length", 1},
                                            {"irregularity", 1},
                                            {"seed", 1},
                                            {"sub-steps", 1},
                                            {"compare-steps", 1},
                                            {"anti-roll-stiffness", 1},
                                            {"primary-half-spacing", 1},
                                            {"secondary-half-spacing", 1},
                                            {"critical-speed", 0},
                                            {"from-kmh", 1},
                                            {"step-kmh", 1},
                                            {"resolution-kmh", 1},
                                            {"duration", 1},
                                            {"method", 1},
                                            {"rate-kmh-s", 1}};
static const char *const kMethods[] = {"sweep", "falling"};
static const char *const kPresets[] = {"manchester", "seed"};
static const char *const kIrregularities[] = {"none", "low", "high"};

static void usage(FILE *f) {
    fprintf(
        f,
        "usage: bench_vehicle [--preset P] [--speed-kmh V] [--length M] [--irregularity I]\n"
        "                     [--seed N] [--sub-steps N] [--compare-steps N]\n"
        "                     [--anti-roll-stiffness NM/RAD]\n"
        "       bench_vehicle --critical-speed [--preset P] [--from-kmh V] [--step-kmh V]\n"
        "                     [--resolution-kmh V] [--duration S] [--sub-steps N]\n"
        "The vehicle alone on straight track: wall time, real-time factor and the shares of\n"
        "contact, suspension and ODE; the fast contact against the full search per wheel.\n"
        "  --preset P              manchester (default: Manchester benchmark vehicle 1) or\n"
        "                          seed (the seed paper's Table 1, completed from the\n"
        "                          Manchester vehicle; it rolls over in 3-D, the run stops\n"
        "                          at 499 m, exit 1)\n"
        "  --speed-kmh V           speed [km/h], (0, 500] (default 250)\n"
        "  --length M              track run [m], (0, 100000] (default 600: the seed's run)\n"
        "  --irregularity I        none, low (default) or high: the German high-speed\n"
        "                          spectrum's level, seed --seed, wavelengths 1..120 m\n"
        "  --seed N                the irregularity's random phases, 0..2^31-1 (default 1)\n"
        "  --sub-steps N           ODE sub-steps per 1 ms macro step, 1..100 (default 10)\n"
        "  --compare-steps N       macro steps of the fast / full contact comparison,\n"
        "                          0..100000 (default 500; 0 skips it)\n"
        "  --anti-roll-stiffness NM/RAD  roll stiffness of an anti-roll bar per bogie [N m/rad],\n"
        "                          [0, 1e10] (default: the preset's, none)\n"
        "  --primary-half-spacing M    lateral half-spacing of the axle boxes [m], (0, 1.25]\n"
        "                          (default: the preset's, 1.0)\n"
        "  --secondary-half-spacing M  lateral half-spacing of the secondary springs [m],\n"
        "                          (0, 1.45] (default: the preset's, 1.0)\n"
        "  --critical-speed        instead of the run: the critical speed on perfect track by\n"
        "                          a speed sweep with a decay criterion (2 mm shift of\n"
        "                          wheelset 0; stable when the last second's largest |y| is\n"
        "                          below half the first second's)\n"
        "  --method M              sweep (default: a speed sweep with the decay criterion)\n"
        "                          or falling (the nonlinear critical speed: from a limit\n"
        "                          cycle at --from-kmh the speed falls at --rate-kmh-s until\n"
        "                          the cycle dies, its largest |y| over 1 s below 1 mm)\n"
        "  --from-kmh V            first speed [km/h], (0, 500] (default: sweep 100, steps\n"
        "                          up; falling 400, falls from there)\n"
        "  --step-kmh V            sweep: its step [km/h], (0, 500] (default 50)\n"
        "  --resolution-kmh V      sweep: bisection down to this [km/h], (0, 100] (default 2)\n"
        "  --duration S            sweep: simulated time per speed [s], [3, 60] (default 6)\n"
        "  --rate-kmh-s R          falling: how fast the speed falls [km/h per s], [0.1, 100]\n"
        "                          (default 5)\n"
        "  -h, --help              this text\n"
        "A benchmark: it always prints its timings.\n");
}

/* What every model of a run shares: profiles, irregularity and track. */
typedef struct Setup {
    wrProfile *wheel, *rail;
    wrIrregularity *irr;
    wrTrack *track;
    roVehicleDef vd;
    int subSteps;
} Setup;

typedef struct Model {
    dWorldID world;
    roStepper *st;
    roVehicle *veh;
    double wall; /* wall time of the macro steps [s] */
    double cpu;  /* the process's CPU time in them [s] (NaN: no such clock) */
    char err[RO_ERR_MAX];
} Model;

static void modelDestroy(Model *m) {
    roStepperDestroy(m->st);
    if (m->world) dWorldDestroy(m->world);
    memset(m, 0, sizeof *m);
}

/* The vehicle of s at speed V [m/s] in a new world; fastContact as roWheelsetDef's. */
static int modelInit(Model *m, const Setup *s, double V, int fastContact) {
    memset(m, 0, sizeof *m);
    m->world = dWorldCreate();
    dWorldSetGravity(m->world, 0, 0, -9.81);
    roStepperDef sd = roDefaultStepperDef();
    sd.subSteps = s->subSteps;
    if (roStepperCreate(m->world, NULL, &sd, &m->st, m->err, sizeof m->err) != RO_OK) return 0;
    roVehicleDef vd = s->vd;
    vd.speed = V;
    vd.wheelset.fastContact = fastContact;
    return roStepperAddVehicle(m->st, &vd, &m->veh, m->err, sizeof m->err) == RO_OK &&
           roStepperStart(m->st, m->err, sizeof m->err) == RO_OK;
}

/* The process's CPU time [s]; NaN without the POSIX clock.  On a machine shared with other
 * work the wall time also counts the time the process waited for a core: the CPU time is the
 * cost on one core that the benchmark's target is about. */
static double cpuNow(void) {
    struct timespec ts;
    if (clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts) != 0) return NAN;
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int modelStep(Model *m) {
    double t0 = cliNow(), c0 = cpuNow();
    roStatus s = roStepperStep(m->st, m->err, sizeof m->err);
    m->wall += cliNow() - t0;
    m->cpu += cpuNow() - c0;
    return s == RO_OK;
}

/* Running extremes and rms of one signal. */
typedef struct Signal {
    double max, min, sum2;
    long n;
} Signal;
static void signalAdd(Signal *g, double v) {
    if (g->n == 0 || v > g->max) g->max = v;
    if (g->n == 0 || v < g->min) g->min = v;
    g->sum2 += v * v;
    g->n++;
}
static double signalRms(const Signal *g) { return g->n ? sqrt(g->sum2 / (double)g->n) : 0.0; }

/* The main run and the contact comparison. */
static int benchRun(const Setup *s, const char *preset, double V, double length, int compare) {
    Model m;
    if (!modelInit(&m, s, V, 1)) {
        fprintf(stderr, "bench_vehicle: %s\n", m.err);
        modelDestroy(&m);
        return CLI_EXIT_FAILED;
    }
    double H = roStepperMacroStep(m.st);
    long steps = lround(length / V / H);
    const int idx[3] = {RO_VEHICLE_WHEELSET(0), RO_VEHICLE_BOGIE(0), RO_VEHICLE_CAR_BODY};
    const char *names[3] = {"wheelset 0", "bogie 0", "car body"};
    double z0[3], q0 = roVehicleStaticWheelLoad(m.veh);
    for (int i = 0; i < 3; i++)
        z0[i] = dBodyGetPosition(roVehicleBody(m.veh, idx[i]))[2];
    Signal dz[3] = {{0}}, yw = {0}, roll = {0};
    double qMax = 0.0, yMax = 0.0, yqMax = 0.0;
    long flange = 0;
    int ok = 1;
    roVehicleState vs;
    for (long k = 0; k < steps && ok; k++) {
        ok = modelStep(&m);
        if (!ok) break;
        roVehicleGetState(m.veh, &vs);
        for (int i = 0; i < 3; i++)
            signalAdd(&dz[i], vs.body[idx[i]].position[2] - z0[i]);
        signalAdd(&roll, vs.carBodyRoll);
        for (int w = 0; w < 4; w++) {
            const double *pw = vs.body[RO_VEHICLE_WHEELSET(w)].position;
            wrRailIrregularity ir;
            if (wrTrackIrregularityAt(s->track, pw[0], &ir, m.err, sizeof m.err) != WR_OK) {
                ok = 0;
                break;
            }
            signalAdd(&yw, pw[1] - 0.5 * (ir.yL + ir.yR));
            for (int side = 0; side < 2; side++) {
                const roWheelState *ws = &vs.wheel[w][side];
                qMax = fmax(qMax, ws->Q);
                yMax = fmax(yMax, fabs(ws->Y));
                if (isfinite(ws->yq)) yqMax = fmax(yqMax, fabs(ws->yq));
                flange += ws->flange;
            }
        }
    }
    long done = lround(roStepperTime(m.st) / H);
    printf("bench_vehicle: %s preset, %g km/h, %.0f m of straight track, %s; macro step %g s, "
           "%d ODE sub-steps (%g s), fast contact evaluation\n",
           preset, V * 3.6, length, s->irr ? "irregular" : "no irregularity", H, s->subSteps,
           H / s->subSteps);
    if (!ok) {
        printf("  the run stopped after %ld of %ld macro steps (%.3f s, x = %.1f m): %s\n", done,
               steps, roStepperTime(m.st), V * roStepperTime(m.st), m.err);
        fprintf(stderr, "bench_vehicle: the run stopped at x = %.1f m: %s\n",
                V * roStepperTime(m.st), m.err);
    }
    double tCat, tOde, tCoup, tPan, tWr, tSus;
    roStepperTimings(m.st, &tCat, &tOde, &tCoup);
    roStepperProducerTimings(m.st, &tPan, &tWr, &tSus, NULL);
    double sim = roStepperTime(m.st), wall = m.wall;
    printf("  simulated %.3f s in %.3f s of wall time: real-time factor %.2f; %.2f us per "
           "sub-step\n",
           sim, wall, sim / wall, 1e6 * wall / ((double)done * s->subSteps));
    if (isfinite(m.cpu) && m.cpu > 0)
        printf("  on the process's CPU time (%.3f s; the wall time also holds the waits for a core "
               "of a shared machine): real-time factor %.2f; %.2f us per sub-step\n",
               m.cpu, sim / m.cpu, 1e6 * m.cpu / ((double)done * s->subSteps));
    if (wall > 0)
        printf("  shares of the wall time: wheel-rail contacts %.1f %%, suspension %.1f %%, "
               "dWorldStep %.1f %%, speed motor and the rest of the coupling %.1f %%, the "
               "stepper's own work %.1f %%\n",
               100 * tWr / wall, 100 * tSus / wall, 100 * tOde / wall,
               100 * (tCoup - tWr - tSus - tPan) / wall, 100 * (wall - tCoup - tOde - tCat) / wall);
    printf("  vertical displacement from the static height, rms / min / max [mm]:");
    for (int i = 0; i < 3; i++)
        printf("%s %s %.3f / %.3f / %.3f", i ? ";" : "", names[i], 1e3 * signalRms(&dz[i]),
               1e3 * dz[i].min, 1e3 * dz[i].max);
    printf(
        "\n  car body roll %.2f .. %.2f mrad; wheelsets' lateral position on the track (from the "
        "rails' mean) %.3f .. %.3f mm (rms %.3f); largest wheel load Q %.1f kN (static %.1f), "
        "lateral force |Y| %.1f kN, |Y/Q| %.3f; flange contacts (contact angle > %.2f rad) in "
        "%ld of %ld wheel samples\n",
        1e3 * roll.min, 1e3 * roll.max, 1e3 * yw.min, 1e3 * yw.max, 1e3 * signalRms(&yw),
        1e-3 * qMax, 1e-3 * q0, 1e-3 * yMax, yqMax, RO_FLANGE_CONTACT_ANGLE, flange, 2 * yw.n);
    modelDestroy(&m);
    if (!ok || compare == 0) return ok ? CLI_EXIT_OK : CLI_EXIT_FAILED;

    /* the fast contact evaluation against the full search, side by side */
    Model f, g;
    int okF = modelInit(&f, s, V, 1), okG = okF && modelInit(&g, s, V, 0);
    if (!okF || !okG) {
        fprintf(stderr, "bench_vehicle: %s\n", okF ? g.err : f.err);
        modelDestroy(&f);
        modelDestroy(&g);
        return CLI_EXIT_FAILED;
    }
    double dQ = 0.0;
    for (int k0 = 0; k0 < compare && ok; k0 += BLOCK) {
        int k1 = k0 + BLOCK < compare ? k0 + BLOCK : compare;
        for (int k = k0; k < k1 && ok; k++)
            ok = modelStep(&f);
        for (int k = k0; k < k1 && ok; k++)
            ok = modelStep(&g);
        if (!ok) break;
        roVehicleState a, b;
        roVehicleGetState(f.veh, &a);
        roVehicleGetState(g.veh, &b);
        for (int w = 0; w < 4; w++)
            for (int side = 0; side < 2; side++)
                dQ = fmax(dQ, fabs(a.wheel[w][side].Q - b.wheel[w][side].Q));
    }
    if (!ok) {
        fprintf(stderr, "bench_vehicle: comparison: %s%s\n", f.err, g.err);
    } else {
        double wf, wg;
        roStepperProducerTimings(f.st, NULL, &wf, NULL, NULL);
        roStepperProducerTimings(g.st, NULL, &wg, NULL, NULL);
        double per = 8.0 * compare * s->subSteps;
        printf("  contact per wheel and sub-step (geometry, Hertz, creepages, creep forces), %d "
               "macro steps of each in alternating blocks of %d: fast %.2f us, full search "
               "%.2f us, ratio full / fast %.2f; whole run real-time factor fast %.2f, full "
               "%.2f; largest difference of a wheel load between the two runs %.3g N (their "
               "paths part: the fast contact's positions differ by up to ~1e-7 m; its per-pose "
               "accuracy is test_fast_contact's)\n",
               compare, BLOCK, 1e6 * wf / per, 1e6 * wg / per, wg / wf,
               roStepperTime(f.st) / f.wall, roStepperTime(g.st) / g.wall, dQ);
    }
    modelDestroy(&f);
    modelDestroy(&g);
    return ok ? CLI_EXIT_OK : CLI_EXIT_FAILED;
}

/* One speed of the sweep, kmh [km/h], its line printed: 1 stable, 0 unstable, -1 failed
 * (printed).  Stable: the last second's peak of |y| of wheelset 0 below DECAY x the first
 * second's. */
static int decays(const Setup *s, double kmh, double duration) {
    double V = kmh / 3.6;
    Model m;
    if (!modelInit(&m, s, V, 1)) {
        fprintf(stderr, "bench_vehicle: %g km/h: %s\n", kmh, m.err);
        modelDestroy(&m);
        return -1;
    }
    dBodyID w0 = roVehicleBody(m.veh, RO_VEHICLE_WHEELSET(0));
    const dReal *p = dBodyGetPosition(w0);
    dBodySetPosition(w0, p[0], p[1] + SHIFT, p[2]);
    double H = roStepperMacroStep(m.st);
    long steps = lround(duration / H), perSecond = lround(1.0 / H);
    double first = 0.0, last = 0.0, all = 0.0;
    long flange = 0;
    int ok = 1;
    roWheelState ws;
    for (long k = 0; k < steps && ok; k++) {
        ok = modelStep(&m);
        double y = fabs(dBodyGetPosition(w0)[1]);
        if (k < perSecond) first = fmax(first, y);
        if (k >= steps - perSecond) last = fmax(last, y);
        all = fmax(all, y);
        for (int side = 0; side < 2 && ok; side++) {
            roWheelsetGetWheel(roVehicleWheelset(m.veh, 0), (wrSide)side, &ws);
            flange += ws.flange;
        }
    }
    if (!ok) fprintf(stderr, "bench_vehicle: %g km/h: %s\n", kmh, m.err);
    modelDestroy(&m);
    if (!ok) return -1;
    int stable = last < DECAY * first;
    printf("  %6.1f km/h: last / first second %.3f, largest |y| %.2f mm, flange contacts of "
           "wheelset 0 in %ld wheel samples: %s\n",
           kmh, last / first, 1e3 * all, flange, stable ? "stable" : "unstable");
    return stable;
}

static int criticalSpeed(const Setup *s, const char *preset, double from, double step,
                         double resolution, double duration) {
    printf("bench_vehicle --critical-speed: %s preset on perfect straight track, %d ODE "
           "sub-steps per 1 ms; at each speed wheelset 0 shifted %.0f mm, %.0f s simulated; "
           "stable when the largest |y| of wheelset 0 over the last second is below %.1f x "
           "that of the first\n",
           preset, s->subSteps, 1e3 * SHIFT, duration, DECAY);
    double lo = NAN, hi = NAN, wall0 = cliNow();
    for (double v = from; v <= MAX_KMH + 1e-9; v += step) {
        int r = decays(s, v, duration);
        if (r < 0) return CLI_EXIT_FAILED;
        if (r) {
            lo = v;
        } else {
            hi = v;
            break;
        }
    }
    if (!isfinite(hi)) {
        printf("  stable up to %g km/h: no critical speed below it\n", lo);
        return CLI_EXIT_OK;
    }
    if (!isfinite(lo)) {
        printf("  unstable already at %g km/h: lower --from-kmh\n", hi);
        return CLI_EXIT_OK;
    }
    while (hi - lo > resolution) {
        double v = 0.5 * (lo + hi);
        int r = decays(s, v, duration);
        if (r < 0) return CLI_EXIT_FAILED;
        if (r)
            lo = v;
        else
            hi = v;
    }
    printf("  critical speed: between %.1f and %.1f km/h (%.1f .. %.1f m/s); sweep wall time "
           "%.1f s\n",
           lo, hi, lo / 3.6, hi / 3.6, cliNow() - wall0);
    return CLI_EXIT_OK;
}

/* The nonlinear critical speed by a run with slowly falling speed: from a limit cycle at
 * `from` (2 mm shift, 3 s to settle) the speed motor's target falls at `rate` km/h per s
 * (roVehicleSetSpeed every macro step) until the largest |y| of wheelset 0 over the last
 * second is below DEAD; the speed at which that peak last exceeded half the cycle's
 * amplitude is where the cycle started to die. */
#define DEAD 1e-3
static int fallingSpeed(const Setup *s, const char *preset, double from, double rate) {
    printf("bench_vehicle --critical-speed --method falling: %s preset on perfect straight "
           "track, %d ODE sub-steps per 1 ms; wheelset 0 shifted %.0f mm at %.1f km/h, 3 s to "
           "settle, then the speed falls at %g km/h per s until the largest |y| of wheelset 0 "
           "over 1 s is below %.1f mm\n",
           preset, s->subSteps, 1e3 * SHIFT, from, rate, 1e3 * DEAD);
    Model m;
    if (!modelInit(&m, s, from / 3.6, 1)) {
        fprintf(stderr, "bench_vehicle: %s\n", m.err);
        modelDestroy(&m);
        return CLI_EXIT_FAILED;
    }
    dBodyID w0 = roVehicleBody(m.veh, RO_VEHICLE_WHEELSET(0));
    const dReal *p0 = dBodyGetPosition(w0);
    dBodySetPosition(w0, p0[0], p0[1] + SHIFT, p0[2]);
    double H = roStepperMacroStep(m.st), wall0 = cliNow();
    int perSecond = (int)lround(1.0 / H), n = 0, ok = 1;
    double *win = calloc((size_t)perSecond, sizeof(double)); /* |y| over the last second */
    if (!win) {
        modelDestroy(&m);
        return CLI_EXIT_FAILED;
    }
    double amp = 0.0, kmh = from, vDying = NAN, lastReport = 0.0;
    int dead = 0;
    for (long k = 0; ok && !dead && kmh > 0.2 * from; k++) {
        double t = (double)k * H;
        if (t > 3.0) {
            kmh = from - rate * (t - 3.0);
            if (roVehicleSetSpeed(m.veh, kmh / 3.6, m.err, sizeof m.err) != RO_OK) break;
        }
        ok = modelStep(&m);
        win[n] = fabs(dBodyGetPosition(w0)[1]);
        n = (n + 1) % perSecond;
        if (k + 1 < perSecond || (k + 1) % (perSecond / 2) != 0) continue;
        double peak = 0.0;
        for (int i = 0; i < perSecond; i++)
            peak = fmax(peak, win[i]);
        if (fabs(t - 3.0) < 0.5 * H || (t < 3.0 && t + H >= 3.0)) amp = peak;
        if (t < 3.0 + H) continue;
        if (amp < 2.0 * SHIFT) {
            printf("  no limit cycle at %.1f km/h (largest |y| %.2f mm after 3 s): start above "
                   "the critical speed (--from-kmh)\n",
                   from, 1e3 * amp);
            free(win);
            modelDestroy(&m);
            return CLI_EXIT_OK;
        }
        if (peak > 0.5 * amp) vDying = kmh;
        if (t - lastReport >= 5.0 - 1e-9) {
            printf("  %6.1f km/h: largest |y| over the last second %.2f mm\n", kmh, 1e3 * peak);
            lastReport = t;
        }
        dead = peak < DEAD;
    }
    free(win);
    if (!ok) {
        fprintf(stderr, "bench_vehicle: %s\n", m.err);
        modelDestroy(&m);
        return CLI_EXIT_FAILED;
    }
    if (dead)
        printf("  limit cycle of %.2f mm at the start; it began to die below %.1f km/h (largest "
               "|y| over 1 s under half the cycle's) and was gone at %.1f km/h: nonlinear "
               "critical speed about %.0f km/h (%.1f m/s), within the fall of the last second "
               "(%g km/h); wall time %.1f s\n",
               1e3 * amp, vDying, kmh, vDying, vDying / 3.6, rate, cliNow() - wall0);
    else
        printf("  the limit cycle lasted down to %.1f km/h\n", kmh);
    modelDestroy(&m);
    return CLI_EXIT_OK;
}

int main(int argc, char **argv) {
    int preset = 0, irregularity = 1, subSteps = 10, compare = 500, seed = 1;
    double kmh = 250.0, length = 600.0, antiRoll = NAN, primaryB = NAN, secondaryB = NAN;
    double from = NAN, step = 50.0, resolution = 2.0, duration = 6.0, rate = 5.0;
    int method = 0;
    cliParser p;
    cliParserInit(&p, "bench_vehicle", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    for (int k; (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k);
        int good = 1;
        switch (k) {
        case O_PRESET:
            good = cliParseChoice(&p, k, v, kPresets, 2, &preset);
            break;
        case O_SPEED:
            good = cliParseNumber(&p, k, v, 0, MAX_KMH, CLI_OPEN_LO, &kmh);
            break;
        case O_LENGTH:
            good = cliParseNumber(&p, k, v, 0, 1e5, CLI_OPEN_LO, &length);
            break;
        case O_IRREGULARITY:
            good = cliParseChoice(&p, k, v, kIrregularities, 3, &irregularity);
            break;
        case O_SEED:
            good = cliParseInt(&p, k, v, 0, 2147483647, &seed);
            break;
        case O_SUB_STEPS:
            good = cliParseInt(&p, k, v, 1, 100, &subSteps);
            break;
        case O_COMPARE_STEPS:
            good = cliParseInt(&p, k, v, 0, 100000, &compare);
            break;
        case O_ANTI_ROLL:
            good = cliParseNumber(&p, k, v, 0, 1e10, CLI_CLOSED, &antiRoll);
            break;
        case O_PRIMARY_SPACING:
            good = cliParseNumber(&p, k, v, 0, 1.25, CLI_OPEN_LO, &primaryB);
            break;
        case O_SECONDARY_SPACING:
            good = cliParseNumber(&p, k, v, 0, 1.45, CLI_OPEN_LO, &secondaryB);
            break;
        case O_CRITICAL:
            break;
        case O_FROM:
            good = cliParseNumber(&p, k, v, 0, MAX_KMH, CLI_OPEN_LO, &from);
            break;
        case O_STEP:
            good = cliParseNumber(&p, k, v, 0, MAX_KMH, CLI_OPEN_LO, &step);
            break;
        case O_RESOLUTION:
            good = cliParseNumber(&p, k, v, 0, 100, CLI_OPEN_LO, &resolution);
            break;
        case O_DURATION:
            good = cliParseNumber(&p, k, v, 3, 60, CLI_CLOSED, &duration);
            break;
        case O_METHOD:
            good = cliParseChoice(&p, k, v, kMethods, 2, &method);
            break;
        case O_RATE:
            good = cliParseNumber(&p, k, v, 0.1, 100, CLI_CLOSED, &rate);
            break;
        }
        if (!good) return CLI_EXIT_USAGE;
    }
    int critical = cliGiven(&p, O_CRITICAL);
    static const int runOnly[] = {O_SPEED, O_LENGTH, O_IRREGULARITY, O_SEED, O_COMPARE_STEPS};
    static const int sweepOnly[] = {O_FROM, O_STEP, O_RESOLUTION, O_DURATION, O_METHOD, O_RATE};
    for (size_t i = 0; i < sizeof runOnly / sizeof *runOnly; i++)
        if (critical && cliConflicts(&p, O_CRITICAL, runOnly[i],
                                     "the sweep runs on perfect track at its own speeds"))
            return CLI_EXIT_USAGE;
    for (size_t i = 0; i < sizeof sweepOnly / sizeof *sweepOnly; i++)
        if (cliRequires(&p, sweepOnly[i], O_CRITICAL, "it sets the speed sweep"))
            return CLI_EXIT_USAGE;
    if (method == 0 && cliGiven(&p, O_RATE))
        return cliUsageError(&p, "--rate-kmh-s belongs to --method falling");
    if (method == 1 &&
        (cliGiven(&p, O_STEP) || cliGiven(&p, O_RESOLUTION) || cliGiven(&p, O_DURATION)))
        return cliUsageError(&p, "--step-kmh, --resolution-kmh and --duration belong to "
                                 "--method sweep");
    if (isnan(from)) from = method == 0 ? 100.0 : 400.0;

    dInitODE2(0);
    Setup s;
    memset(&s, 0, sizeof s);
    s.subSteps = subSteps;
    s.vd = preset == 0 ? roDefaultVehicleDef() : roSeedVehicleDef();
    if (isfinite(antiRoll)) s.vd.antiRollStiffness = antiRoll;
    if (isfinite(primaryB)) s.vd.primaryHalfSpacing = primaryB;
    if (isfinite(secondaryB)) s.vd.secondaryHalfSpacing = secondaryB;
    char err[RO_ERR_MAX] = "";
    int rc = CLI_EXIT_FAILED;
    wrTrackDef td = wrDefaultTrackDef();
    if (wrProfileCreateS1002(&s.wheel, err, sizeof err) != WR_OK ||
        wrProfileCreate60E1(&s.rail, err, sizeof err) != WR_OK)
        goto done;
    if (!critical && irregularity > 0) {
        wrIrregularityDef id = wrDefaultIrregularityDef();
        id.spectrum = irregularity == 1 ? WR_SPECTRUM_GERMAN_LOW : WR_SPECTRUM_GERMAN_HIGH;
        id.seed = (uint64_t)seed;
        id.length = fmax(id.length, length + 100.0);
        if (wrIrregularityGenerate(&id, &s.irr, err, sizeof err) != WR_OK) goto done;
        td.irregularity = s.irr;
        /* the irregularity fades in ahead of the leading wheelset (the vehicle starts in its
         * static state on the design track, roVehicleDef.startX = 0) */
        td.fadeStart = 0.5 * (s.vd.bogieSpacing + s.vd.wheelbase) + FADE_GAP;
        td.fadeLength = FADE_LENGTH;
    }
    if (wrTrackCreate(&td, &s.track, err, sizeof err) != WR_OK) goto done;
    s.vd.wheelset.wheel = s.wheel;
    s.vd.wheelset.rail = s.rail;
    s.vd.wheelset.track = s.track;
    if (critical && method == 1)
        rc = fallingSpeed(&s, kPresets[preset], from, rate);
    else if (critical)
        rc = criticalSpeed(&s, kPresets[preset], from, step, resolution, duration);
    else
        rc = benchRun(&s, kPresets[preset], kmh / 3.6, length, compare);
done:
    if (err[0]) fprintf(stderr, "bench_vehicle: %s\n", err);
    wrTrackDestroy(s.track);
    wrIrregularityDestroy(s.irr);
    wrProfileDestroy(s.wheel);
    wrProfileDestroy(s.rail);
    dCloseODE();
    return cliFinishOutput("bench_vehicle", rc);
}
