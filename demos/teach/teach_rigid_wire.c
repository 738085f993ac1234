/* teach_rigid_wire.c - one pantograph under a rigid wire and under the flexible catenary.
 *
 * Shows: the EN 50318 two-mass pantograph (roPantograph, on a carrier at constant speed)
 * twice over the same line: once under the flexible EN 50318:2002 reference catenary
 * (ancfCatenaryCreate: form-found ANCF contact and messenger wires, droppers, steady arms;
 * here with fewer spans so that a run lasts about a second), once under a rigid wire
 * (roStepperSetRigidWire) at exactly the height the catenary's contact wire has in its
 * static state (the same geometry, no elasticity, no mass).  The reader should see, in the
 * overlaid contact forces (20 Hz low-pass, EN 50318's filter), that both swing about the
 * same mean - the static uplift force F0, since the mean contact force carries the
 * pantograph's constant uplift (Newton: the head does not rise on average) - but that the
 * rigid wire is far from the gentle limit one might expect: its static shape sags between
 * the droppers (q l^2 / (8 T) = 3.4 mm over 6.375 m), the head runs over these sags at
 * v / 6.375 m = 10.9 Hz at 250 km/h, close to the head's own resonance on the contact
 * spring, sqrt(k / m_head) / (2 pi) = 13.3 Hz, and the force swings by hundreds of newtons,
 * with loss of contact.  The flexible wire gives way under the head: the same sags are
 * pressed out by the uplift, and what remains is the slower variation of the wire's
 * stiffness along the span (soft at mid-span, stiff at the supports) and its waves.  The
 * printed figures: the mean Fm and the standard deviation sigma of each over the two middle
 * spans, and the sag of the rigid wire.
 * Plot (rigid_wire.png): both filtered forces against the head's position, the analysis
 * section between dashed lines.  Files: force.csv, rigid_wire.gp, rigid_wire.png. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "railode.h"
#include "teach.h"

static const char *kHelp =
    "teach_rigid_wire - the EN 50318 pantograph under a rigid wire (the catenary's static\n"
    "        contact-wire height, no elasticity) and under the flexible EN 50318 catenary:\n"
    "        contact-force series overlaid, mean and sigma of each.  SI units.\n"
    "\n"
    "usage: teach_rigid_wire [options]\n"
    "  --speed-kmh V    speed, km/h, [50, 300]                          (default 250)\n"
    "  --spans N        spans of 60 m the head runs, even, 4 .. 10; the statistics are\n"
    "                   taken over the middle two                       (default 4)\n"
    "  --extra-spans N  spans added at each end, 1 .. 4, so that the wave the head sends\n"
    "                   backwards returns after the section             (default 2)\n"
    "  --uplift N       static uplift force F0, N, [50, 300]            (default "
    "120)\n" TEACH_OUTPUT_HELP
    "Writes force.csv, rigid_wire.gp and (with gnuplot) rigid_wire.png into the run folder.\n"
    "\n";

static void usage(FILE *f) { fputs(kHelp, f); }

enum { O_SPEED, O_SPANS, O_EXTRA, O_UPLIFT, O_OUT, O_FORCE, O_COUNT };
static const cliOption kOptions[O_COUNT] = {{"speed-kmh", 1}, {"spans", 1}, {"extra-spans", 1},
                                            {"uplift", 1},    {"out", 1},   {"force", 0}};

enum { F_CSV, F_SCRIPT, F_PNG, F_FILES };
static const char *const kFiles[F_FILES] = {"force.csv", "rigid_wire.gp", "rigid_wire.png"};

#define TABLE_STEP 0.1 /* [m] spacing of the rigid wire's height table (elements: 0.5 m) */

/* The rigid wire: the static contact-wire height, tabulated from x0 every TABLE_STEP. */
typedef struct RigidWire {
    double x0;
    int n;
    double *z;
} RigidWire;

static void rigidHeight(void *user, double x, double t, double *z, double *vz) {
    (void)t;
    const RigidWire *w = user;
    double u = (x - w->x0) / TABLE_STEP;
    int i = (int)floor(u);
    if (i < 0) i = 0;
    if (i > w->n - 2) i = w->n - 2;
    *z = w->z[i] + (u - i) * (w->z[i + 1] - w->z[i]);
    *vz = 0.0; /* it does not move */
}

/* One run, rigid (wire not NULL) or flexible; the head's x relative to x0 and the contact
 * force per macro step into x[], f[] (cap entries); the count, or -1 (printed). */
static int run(ancfCatenary *cat, RigidWire *wire, const roPantographDef *pd, double x0,
               double xEnd, int cap, double *x, double *f, double *F0) {
    char err[RO_ERR_MAX] = "";
    dWorldID world = dWorldCreate();
    dWorldSetGravity(world, 0, 0, -9.81);
    roStepper *st = NULL;
    roPantograph *p = NULL;
    roStepperDef sd = roDefaultStepperDef();
    int ok = roStepperCreate(world, wire ? NULL : cat, &sd, &st, err, sizeof err) == RO_OK;
    if (ok && wire) ok = roStepperSetRigidWire(st, rigidHeight, wire, err, sizeof err) == RO_OK;
    ok = ok && roStepperAddPantograph(st, pd, &p, err, sizeof err) == RO_OK &&
         roStepperStart(st, err, sizeof err) == RO_OK;
    int n = 0;
    for (roPantographState s = {0}; ok && n < cap && s.x < xEnd; n++) {
        ok = roStepperStep(st, err, sizeof err) == RO_OK;
        roPantographGetState(p, &s);
        x[n] = s.x - x0;
        f[n] = s.contactForce;
    }
    if (ok) *F0 = roPantographStaticForce(p);
    if (!ok) fprintf(stderr, "teach_rigid_wire: %s wire: %s\n", wire ? "rigid" : "flexible", err);
    roStepperDestroy(st);
    dWorldDestroy(world);
    return ok ? n : -1;
}

int main(int argc, char **argv) {
    double kmh = 250.0, uplift = 120.0;
    int spans = 4, extra = 2, force = 0, ok = 1;
    const char *outDir = NULL, *v;
    cliParser p;
    cliParserInit(&p, "teach_rigid_wire", usage, kOptions, O_COUNT, argc, argv);
    for (int k; ok && (k = cliParserNext(&p, &v)) != CLI_END;) {
        if (k < 0) return cliExitCode(k);
        if (teachOutputOption(&p, k, O_OUT, O_FORCE, v, &outDir, &force, &ok)) continue;
        switch (k) {
        case O_SPEED:
            ok = cliParseNumber(&p, k, v, 50.0, 300.0, CLI_CLOSED, &kmh);
            break;
        case O_SPANS:
            ok = cliParseInt(&p, k, v, 4, 10, &spans);
            break;
        case O_EXTRA:
            ok = cliParseInt(&p, k, v, 1, 4, &extra);
            break;
        case O_UPLIFT:
            ok = cliParseNumber(&p, k, v, 50.0, 300.0, CLI_CLOSED, &uplift);
            break;
        }
    }
    if (!ok) return CLI_EXIT_USAGE;
    if (spans % 2) return cliUsageError(&p, "--spans %d: expected an even count", spans);
    teachOutput out;
    int rc = teachOutputPrepare(&out, "teach_rigid_wire", outDir, force, kFiles, F_FILES);
    if (rc >= 0) return rc;

    char err[RO_ERR_MAX] = "";
    dInitODE2(0);
    ancfCatenaryDef cd = ancfDefaultCatenaryDef();
    cd.spanCount = spans;
    cd.extraSpans = extra;
    ancfCatenary *cat = NULL;
    ok = ancfCatenaryCreate(&cd, &cat, err, sizeof err) == ANCF_OK;
    if (!ok) fprintf(stderr, "teach_rigid_wire: form finding: %s\n", err);
    /* the rigid wire: the static contact wire's centre-line height over the whole line */
    RigidWire wire = {0.0, 0, NULL};
    double x0 = 0.0, xEnd = 0.0, xLast = 0.0;
    if (ok) {
        ancfMesh *mesh = ancfCatenaryMesh(cat);
        int cw = ancfCatenaryContactWire(cat);
        x0 = ancfCatenarySupportX(cat, extra);
        xEnd = ancfCatenarySupportX(cat, extra + spans);
        xLast = ancfCatenarySupportX(cat, 2 * extra + spans);
        wire.x0 = ancfCatenarySupportX(cat, 0);
        wire.n = (int)((xLast - wire.x0) / TABLE_STEP) + 1;
        wire.z = malloc(sizeof(double) * wire.n);
        ok = wire.z != NULL;
        for (int i = 0; ok && i < wire.n; i++) {
            ancfPoint pt = {cw, 0.0};
            double r[2], xi = fmin(wire.x0 + i * TABLE_STEP, xLast - 1e-3); /* the end: inside */
            ok = ancfWireLocateX(mesh, cw, xi, &pt.s, err, sizeof err) == ANCF_OK &&
                 ancfWireEval(mesh, pt, r, NULL, NULL, err, sizeof err) == ANCF_OK;
            wire.z[i] = r[1];
        }
        if (!ok) fprintf(stderr, "teach_rigid_wire: the static wire: %s\n", err);
    }
    roPantographDef pd = roDefaultPantographDef();
    pd.speed = kmh / 3.6;
    pd.startX = x0;
    pd.upliftForce = uplift;
    const int cap = (int)((xEnd - x0) / pd.speed / roDefaultStepperDef().catenary.h) + 10;
    double *buf = malloc(sizeof(double) * 6 * (size_t)cap);
    ok = ok && buf;
    double *xr = buf, *fr = buf + cap, *xf = buf + 2 * cap, *ff = buf + 3 * cap;
    double *gr = buf + 4 * cap, *gf = buf + 5 * cap, F0 = NAN;
    int nr = ok ? run(cat, &wire, &pd, x0, xEnd, cap, xr, fr, &F0) : -1;
    int nf = nr > 0 ? run(cat, NULL, &pd, x0, xEnd, cap, xf, ff, &F0) : -1;
    ok = nr > 1 && nf > 1;
    double zLow = INFINITY, zHigh = -INFINITY; /* the rigid wire's height in the section */
    for (int i = 0; ok && i < wire.n; i++) {
        double xi = wire.x0 + i * TABLE_STEP - x0;
        if (xi >= (spans / 2 - 1) * cd.spanLength && xi <= (spans / 2 + 1) * cd.spanLength) {
            zLow = fmin(zLow, wire.z[i]);
            zHigh = fmax(zHigh, wire.z[i]);
        }
    }
    roContactStats sr, sf;
    roStatsDef sdef = roDefaultStatsDef();
    sdef.sampleRate = 1.0 / roDefaultStepperDef().catenary.h;
    sdef.sectionStart = (spans / 2 - 1) * cd.spanLength; /* the middle two spans */
    sdef.sectionEnd = (spans / 2 + 1) * cd.spanLength;
    ok = ok &&
         roContactStatistics(&sdef, xr, fr, nr, NULL, NULL, 0, &sr, gr, err, sizeof err) == RO_OK &&
         roContactStatistics(&sdef, xf, ff, nf, NULL, NULL, 0, &sf, gf, err, sizeof err) == RO_OK;
    if (nr > 1 && nf > 1 && !ok) fprintf(stderr, "teach_rigid_wire: statistics: %s\n", err);
    if (ok) {
        printf("EN 50318 pantograph at %g km/h over %d spans of %g m (+%d at each end); "
               "statistics over x = %g .. %g m (20 Hz low-pass)\n",
               kmh, spans, cd.spanLength, extra, sdef.sectionStart, sdef.sectionEnd);
        printf("flexible catenary: Fm %.2f N, sigma %.2f N, min %.1f N, max %.1f N, contact "
               "lost %.1f %% of the time\n",
               sf.mean, sf.sigma, sf.actualMin, sf.actualMax, 100 * sf.lossShare);
        printf("rigid wire:        Fm %.2f N, sigma %.2f N, min %.1f N, max %.1f N, contact "
               "lost %.1f %% of the time; its static height varies by %.2f mm in the section\n",
               sr.mean, sr.sigma, sr.actualMin, sr.actualMax, 100 * sr.lossShare,
               1e3 * (zHigh - zLow));
        printf("static uplift force F0 %.2f N: flexible Fm %+.2f %%, rigid Fm %+.2f %%; sigma "
               "rigid / flexible = %.2f\n",
               F0, 100 * (sf.mean / F0 - 1), 100 * (sr.mean / F0 - 1), sr.sigma / sf.sigma);
    }
    FILE *f = ok ? teachOpen(&out, F_CSV) : NULL;
    ok = ok && f;
    if (ok) fprintf(f, "x_m,rigid_F_N,rigid_F_filtered_N,flexible_F_N,flexible_F_filtered_N\n");
    for (int i = 0; ok && i < (nr < nf ? nr : nf); i++)
        fprintf(f, "%.4f,%.4f,%.4f,%.4f,%.4f\n", xf[i], fr[i], gr[i], ff[i], gf[i]);
    ok = teachClose(&out, f, F_CSV) && ok;
    FILE *g = ok ? teachOpen(&out, F_SCRIPT) : NULL;
    if (g)
        fprintf(g,
                "# teach_rigid_wire: contact force under a rigid and a flexible wire\n"
                "set terminal pngcairo size 1100,550\nset output 'rigid_wire.png'\n"
                "set datafile separator ','\nset grid\nset key top left\n"
                "set title 'EN 50318 pantograph at %g km/h: flexible catenary Fm %.1f N, "
                "sigma %.1f N; rigid wire Fm %.1f N, sigma %.1f N'\n"
                "set xlabel 'head position from the first support [m]'\n"
                "set ylabel 'contact force, 20 Hz low-pass [N]'\n"
                "set arrow 1 from %g, graph 0 to %g, graph 1 nohead dt 2\n"
                "set arrow 2 from %g, graph 0 to %g, graph 1 nohead dt 2\n"
                "plot 'force.csv' skip 1 u 1:5 w l lw 2 t 'flexible catenary', '' skip 1 "
                "u 1:3 w l lw 2 t 'rigid wire (same static height)', %g w l dt 3 lc rgb "
                "'black' t 'F0'\n",
                kmh, sf.mean, sf.sigma, sr.mean, sr.sigma, sdef.sectionStart, sdef.sectionStart,
                sdef.sectionEnd, sdef.sectionEnd, F0);
    ok = ok && g && teachClose(&out, g, F_SCRIPT);
    ok = teachFinish(&out, ok, force, F_SCRIPT, F_PNG, 1);
    free(buf);
    free(wire.z);
    ancfCatenaryDestroy(cat);
    dCloseODE();
    return cliFinishOutput("teach_rigid_wire", ok ? CLI_EXIT_OK : CLI_EXIT_FAILED);
}
