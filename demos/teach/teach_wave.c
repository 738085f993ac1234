/* teach_wave.c - a wave running along a tensioned wire (ANCF dynamics).
 *
 * Shows: ancfDynamics (generalised-alpha) on one straight wire with the EN 50318 contact
 * wire's data (ancfDefaultWireDef: EA 17.7 MN, EI 195 N m^2, 1.35 kg/m), tensioned to T by
 * the elements' stress-free stretch lambda0 = 1 / (1 + T / EA) between two anchored ends,
 * without gravity and without damping.  The left end is lifted and lowered once: a stiff
 * vertical spring whose anchor follows a Gaussian pulse A exp(-((t - t0) / tau)^2) drags it.
 * The reader should see the pulse run along the wire at the speed of a string,
 * c = sqrt(T / (rho A)) (d'Alembert), keep its shape, and come back inverted after the
 * reflection at the anchored right end.  The printed figure: the front's speed (the time the
 * pulse's leading edge reaches half its height at two stations, divided into their distance)
 * against c.  Bending adds EI k^2 to T k^2 in the dispersion relation
 * rho A omega^2 = T k^2 + EI k^4, so a wave of wavenumber k runs at c sqrt(1 + EI k^2 / T)
 * (phase) and its energy at about c (1 + 1.5 EI k^2 / T) (group); the demo prints that
 * change at the pulse's wavenumber k = 2 / (c tau) (where the Gaussian's spectrum has fallen
 * to 1/e): +0.24 % at the defaults, below the accuracy of the measurement.
 * Plots: wave.png, the space-time map of the wire's height (the pulse a straight line of
 * slope c, dashed: x = c (t - t0)); wave.gif, an animation of the wire (gnuplot's gif
 * terminal).  Files: spacetime.csv, stations.csv, wave.gp, wave.png, wave.gif. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "ancf.h"
#include "teach.h"

static const char *kHelp =
    "teach_wave - a pulse running along a tensioned contact wire (ANCF dynamics) against the\n"
    "        wave speed of a string, c = sqrt(T / (rho A)).  SI units.\n"
    "\n"
    "usage: teach_wave [options]\n"
    "  --tension N      wire tension T, N, [1e3, 1e5]                  (default 20000)\n"
    "  --length M       wire length, m, [20, 1000]                     (default 120)\n"
    "  --element M      element length, m, [0.05, 2]                   (default 0.5)\n"
    "  --tau S          pulse duration tau, s, [0.005, 0.5]            (default 0.04)\n"
    "  --amplitude M    pulse height A, m, [1e-4, 0.5]                 (default 0.05)\n"
    "  --step S         time step h, s, [1e-5, 1e-2]                   (default 5e-4)\n"
    "  --duration S     simulated time, s, [0.1, 20]; 0 (default): until the reflected\n"
    "                   pulse is back at the middle of the wire\n" TEACH_OUTPUT_HELP
    "The stations of the speed measurement are at 1/4 and 3/4 of the length; the pulse must\n"
    "reach the second before --duration ends.  Writes spacetime.csv, stations.csv, wave.gp\n"
    "and (with gnuplot) wave.png and wave.gif into the run folder.\n"
    "\n";

static void usage(FILE *f) { fputs(kHelp, f); }

enum { O_TENSION, O_LENGTH, O_ELEMENT, O_TAU, O_AMP, O_STEP, O_DURATION, O_OUT, O_FORCE, O_COUNT };
static const cliOption kOptions[O_COUNT] = {{"tension", 1},  {"length", 1},    {"element", 1},
                                            {"tau", 1},      {"amplitude", 1}, {"step", 1},
                                            {"duration", 1}, {"out", 1},       {"force", 0}};

#define FRAMES_MAX 120 /* snapshots of the animation and the space-time map */
#define DRIVE_STIFFNESS                                                                            \
    1e8 /* [choice] the end spring, N/m: 2500 times T / element at the                             \
           defaults, so the end follows its anchor to 4e-4 */

typedef struct Opts {
    double T, L, dx, tau, A, h, duration;
    const char *out;
    int force;
} Opts;

static int parseOptions(int argc, char **argv, Opts *o) {
    cliParser p;
    cliParserInit(&p, "teach_wave", usage, kOptions, O_COUNT, argc, argv);
    const char *v;
    int ok = 1;
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k);
        if (teachOutputOption(&p, k, O_OUT, O_FORCE, v, &o->out, &o->force, &ok)) continue;
        switch (k) {
        case O_TENSION:
            ok = cliParseNumber(&p, k, v, 1e3, 1e5, CLI_CLOSED, &o->T);
            break;
        case O_LENGTH:
            ok = cliParseNumber(&p, k, v, 20.0, 1000.0, CLI_CLOSED, &o->L);
            break;
        case O_ELEMENT:
            ok = cliParseNumber(&p, k, v, 0.05, 2.0, CLI_CLOSED, &o->dx);
            break;
        case O_TAU:
            ok = cliParseNumber(&p, k, v, 0.005, 0.5, CLI_CLOSED, &o->tau);
            break;
        case O_AMP:
            ok = cliParseNumber(&p, k, v, 1e-4, 0.5, CLI_CLOSED, &o->A);
            break;
        case O_STEP:
            ok = cliParseNumber(&p, k, v, 1e-5, 1e-2, CLI_CLOSED, &o->h);
            break;
        case O_DURATION:
            ok = cliParseNumber(&p, k, v, 0.1, 20.0, CLI_CLOSED, &o->duration);
            break;
        }
    }
    if (!ok) return CLI_EXIT_USAGE;
    int ne = (int)ceil(o->L / o->dx - 1e-9);
    if (ne > 4000)
        return cliUsageError(&p, "--length %g --element %g: %d elements, expected at most 4000",
                             o->L, o->dx, ne);
    return -1;
}

enum { F_SPACE, F_STATIONS, F_SCRIPT, F_PNG, F_GIF, F_FILES };
static const char *const kFiles[F_FILES] = {"spacetime.csv", "stations.csv", "wave.gp", "wave.png",
                                            "wave.gif"};

/* The time the series z (n samples, step h) first reaches half its largest value, linearly
 * interpolated; NaN when it never rises. */
static double frontTime(const double *z, int n, double h) {
    double zmax = 0.0;
    for (int i = 0; i < n; i++)
        if (z[i] > zmax) zmax = z[i];
    for (int i = 1; zmax > 0.0 && i < n; i++)
        if (z[i] >= 0.5 * zmax) return h * (i - 1 + (0.5 * zmax - z[i - 1]) / (z[i] - z[i - 1]));
    return NAN;
}

static void writeScript(FILE *g, const Opts *o, double c, double t0, int frames, double dt) {
    fprintf(g,
            "# teach_wave: space-time map and animation of a pulse on a wire, T = %g N\n"
            "set datafile separator ','\nset terminal pngcairo size 900,600\n"
            "set output 'wave.png'\nset title 'wire height z(x, t) [m]; dashed: x = c (t - t0), "
            "c = sqrt(T/(rho A)) = %.2f m/s; reflected at x = %g m'\n"
            "set xlabel 'x [m]'\nset ylabel 't [s]'\nset view map\nset palette "
            "defined (-1 'blue', 0 'white', 1 'red')\nset cbrange [%g:%g]\n"
            "set xrange [0:%g]\nset yrange [0:*]\n",
            o->T, c, o->L, -o->A, o->A, o->L);
    fprintf(g,
            "splot 'spacetime.csv' skip 1 u 2:1:3 w pm3d notitle, '' skip 1 u (%g*($1-%g)):1:"
            "(0) w l dt 2 lc rgb 'black' t 'x = c (t - t0)'\n",
            c, t0);
    fprintf(g,
            "set terminal gif animate delay 5 size 800,300\nset output 'wave.gif'\n"
            "unset view\nset xlabel 'x [m]'\nset ylabel 'z [m]'\nset yrange [%g:%g]\n",
            -1.2 * o->A, 1.2 * o->A);
    fprintf(g,
            "do for [i=0:%d] {\n  set title sprintf('t = %%.3f s', i * %g)\n"
            "  plot 'spacetime.csv' skip 1 every :::i::i u 2:3 w l lw 2 notitle\n}\n",
            frames - 1, dt);
}

int main(int argc, char **argv) {
    ancfWireDef wd = ancfDefaultWireDef();
    Opts o = {20000.0, 120.0, 0.5, 0.04, 0.05, 5e-4, 0.0, NULL, 0};
    int rc = parseOptions(argc, argv, &o);
    if (rc >= 0) return rc;
    const double rhoA = wd.material.rhoA, EA = wd.material.EA, EI = wd.material.EI;
    const double c = sqrt(o.T / rhoA), t0 = 3.0 * o.tau, x1 = 0.25 * o.L, x2 = 0.75 * o.L;
    const double duration = o.duration > 0.0 ? o.duration : t0 + 1.5 * o.L / c + 3.0 * o.tau;
    if (t0 + x2 / c + 3.0 * o.tau > duration) {
        fprintf(stderr,
                "teach_wave: --duration %g: the pulse needs %.3f s to pass x = %g m "
                "(see teach_wave --help)\n",
                o.duration, t0 + x2 / c + 3 * o.tau, x2);
        return CLI_EXIT_USAGE;
    }
    teachOutput out;
    rc = teachOutputPrepare(&out, "teach_wave", o.out, o.force, kFiles, F_FILES);
    if (rc >= 0) return rc;
    /* the wire: straight along x at z = 0, pre-stretched to T, its right end anchored, the left
     * one fixed in x and held in z by the drive spring */
    const int ne = (int)ceil(o.L / o.dx - 1e-9), steps = (int)ceil(duration / o.h - 1e-9);
    double *x = malloc(sizeof(double) * (ne + 1)), *z = calloc(ne + 1, sizeof(double));
    double *zs = malloc(sizeof(double) * 2 * (size_t)(steps + 1));
    char err[ANCF_ERR_MAX] = "";
    int ok = x && z && zs;
    for (int k = 0; ok && k <= ne; k++)
        x[k] = o.L * k / ne;
    wd.nodeCount = ne + 1;
    wd.x = x;
    wd.z = z;
    wd.lambda0 = 1.0 / (1.0 + o.T / EA);        /* ancf.h: pre-tension T in a straight element */
    wd.material.alpha = wd.material.beta = 0.0; /* undamped: the string of d'Alembert */
    ancfMesh *m = NULL;
    ancfDynamics *d = NULL;
    int w = -1, drive = -1;
    ancfGroundSpringDef gs = ancfDefaultGroundSpringDef();
    gs.p.wire = 0;
    gs.p.s = 0.0;
    gs.kz = DRIVE_STIFFNESS;
    ancfDynamicsDef dd = ancfDefaultDynamicsDef();
    dd.h = o.h;
    dd.rhoInf = 1.0; /* the trapezoidal rule: no numerical damping of the pulse */
    ancfStatus st = ok ? ancfMeshCreate(&m, err, sizeof err) : ANCF_ENOMEM;
    if (st == ANCF_OK) st = ancfMeshSetGravity(m, 0.0, err, sizeof err);
    if (st == ANCF_OK) st = ancfMeshAddWire(m, &wd, &w, err, sizeof err);
    if (st == ANCF_OK) st = ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_X, err, sizeof err);
    if (st == ANCF_OK)
        st = ancfMeshFixNode(m, ancfWireNode(m, w, ne), ANCF_FIX_POSITION, err, sizeof err);
    if (st == ANCF_OK) st = ancfMeshAddGroundSpring(m, &gs, &drive, err, sizeof err);
    if (st == ANCF_OK) st = ancfMeshFinalize(m, err, sizeof err);
    if (st == ANCF_OK) st = ancfDynamicsCreate(m, &dd, &d, err, sizeof err);
    FILE *fs = st == ANCF_OK ? teachOpen(&out, F_SPACE) : NULL;
    FILE *fst = fs ? teachOpen(&out, F_STATIONS) : NULL;
    ok = ok && st == ANCF_OK && fs && fst;
    if (ok) {
        fprintf(fs, "t_s,x_m,z_m\n");
        fprintf(fst, "t_s,drive_z_m,z_at_%gm_m,z_at_%gm_m\n", x1, x2);
    }
    const int every = steps / FRAMES_MAX + 1;
    int frames = 0;
    ancfPoint p1 = {w, x1}, p2 = {w, x2};
    for (int i = 0; ok && i <= steps; i++) {
        if (i > 0) {
            double t = i * o.h, a = o.A * exp(-pow((t - t0) / o.tau, 2));
            st = ancfMeshSetGroundSpringAnchor(m, drive, 0.0, a, err, sizeof err);
            if (st == ANCF_OK) st = ancfDynamicsStep(d, NULL, 0, NULL, err, sizeof err);
            if (st != ANCF_OK) {
                fprintf(stderr, "teach_wave: %s: %s\n", ancfStatusName(st), err);
                ok = 0;
                break;
            }
        }
        double r1[2], r2[2], r0[2];
        ancfPoint p0 = {w, 0.0};
        ancfWireEval(m, p0, r0, NULL, NULL, NULL, 0);
        ancfWireEval(m, p1, r1, NULL, NULL, NULL, 0);
        ancfWireEval(m, p2, r2, NULL, NULL, NULL, 0);
        zs[i] = r1[1];
        zs[steps + 1 + i] = r2[1];
        fprintf(fst, "%.6f,%.6e,%.6e,%.6e\n", i * o.h, r0[1], r1[1], r2[1]);
        if (i % every == 0 && frames < FRAMES_MAX) { /* a snapshot: one block per time */
            for (int k = 0; k <= 2 * ne; k++) {
                ancfPoint pk = {w, o.L * k / (2.0 * ne)};
                double rk[2];
                ancfWireEval(m, pk, rk, NULL, NULL, NULL, 0);
                fprintf(fs, "%.6f,%.4f,%.6e\n", i * o.h, rk[0], rk[1]);
            }
            fprintf(fs, "\n");
            frames++;
        }
    }
    ok = teachClose(&out, fs, F_SPACE) && ok;
    ok = teachClose(&out, fst, F_STATIONS) && ok;
    double ta = NAN, tb = NAN;
    if (ok) {
        ta = frontTime(zs, steps + 1, o.h);
        tb = frontTime(zs + steps + 1, steps + 1, o.h);
        ok = isfinite(ta) && isfinite(tb) && tb > ta;
        if (!ok) fprintf(stderr, "teach_wave: the pulse did not pass both stations\n");
    }
    if (ok) {
        double cm = (x2 - x1) / (tb - ta), k = 2.0 / (c * o.tau), s = EI * k * k / o.T;
        printf("wire: %g m, %d elements, T = %g N, rho A = %g kg/m, EI = %g N m^2; pulse "
               "A = %g m, tau = %g s; %d steps of %g s\n",
               o.L, ne, o.T, rhoA, EI, o.A, o.tau, steps, o.h);
        printf("front (half height) at x = %g m: %.4f s, at x = %g m: %.4f s\n", x1, ta, x2, tb);
        printf("front speed %.2f m/s, string sqrt(T / (rho A)) %.2f m/s, %+.2f %%\n", cm, c,
               100 * (cm / c - 1));
        printf("bending at the pulse's wavenumber k = 2 / (c tau) = %.3f 1/m: EI k^2 / T = %.2e, "
               "phase speed %+.2f %%, group speed %+.2f %%\n",
               k, s, 100 * (sqrt(1 + s) - 1), 100 * ((1 + 2 * s) / sqrt(1 + s) - 1));
    }
    FILE *g = ok ? teachOpen(&out, F_SCRIPT) : NULL;
    if (g) writeScript(g, &o, c, t0, frames, every * o.h);
    ok = ok && g && teachClose(&out, g, F_SCRIPT);
    ok = teachFinish(&out, ok, o.force, F_SCRIPT, F_PNG, 2);
    ancfDynamicsDestroy(d);
    ancfMeshDestroy(m);
    free(x);
    free(z);
    free(zs);
    return cliFinishOutput("teach_wave", ok ? CLI_EXIT_OK : CLI_EXIT_FAILED);
}
