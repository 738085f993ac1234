/* test_string.c - the EN 50318 contact wire as a tensioned string: natural frequencies and
 * static sag.
 *
 * Wire data (en50318.md): T = 20 kN, 1.35 kg/m, EA = 17.7 MN, EI = 195 N m^2, span 60 m.
 * References: the beam-string formula (ancf.md item 3)
 *     f_n = n/(2L) sqrt(T/rhoA) sqrt(1 + (n pi/L)^2 EI/T)
 * and the catenary y(x) = a [cosh((x - L/2)/a) - cosh(L/(2a))], a = H/w (ancf.md item 4). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ancf.h"
#include "rtest.h"

static const double T = 20e3, RHOA = 1.35, EA = 17.7e6, EI = 195.0, LEN = 60.0;

/* A straight wire of ne elements along x from 0 to LEN; lambda0 set by the caller. */
static ancfMesh *wire(int ne, double lambda0, double g, int *w, char *err) {
    double *x = malloc((size_t)(ne + 1) * sizeof(double)),
           *z = calloc((size_t)(ne + 1), sizeof(double));
    for (int k = 0; k <= ne; k++)
        x[k] = LEN * k / ne;
    ancfMesh *m = NULL;
    ancfMeshCreate(&m, err, ANCF_ERR_MAX);
    ancfMeshSetGravity(m, g, err, ANCF_ERR_MAX);
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = ne + 1;
    wd.x = x;
    wd.z = z;
    wd.material.EA = EA;
    wd.material.EI = EI;
    wd.material.rhoA = RHOA;
    wd.lambda0 = lambda0;
    wd.name = "contact";
    ancfMeshAddWire(m, &wd, w, err, ANCF_ERR_MAX);
    free(x);
    free(z);
    return m;
}

/* Pinned at both ends (position fixed, slope free), pre-tension through lambda0 =
 * 1/(1 + T/EA), gravity off.  120 elements of 0.5 m (the catenary's element length,
 * en50318.md) resolve the 20th mode's 6 m wavelength with 12 elements.  Tolerance 0.5 %
 * (the task); the discretisation error of cubic Hermite elements at 12 per wavelength is
 * of order 1e-5, so the check is really on the tension, mass and bending terms. */
static void test_string_frequencies(void) {
    char err[ANCF_ERR_MAX];
    int w, ne = 120;
    ancfMesh *m = wire(ne, 1.0 / (1.0 + T / EA), 0.0, &w, err);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, w, ne), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    double f[20];
    ancfStatus st = ancfModalAnalysis(m, 20, f, NULL, err, ANCF_ERR_MAX);
    RT_CHECK(st == ANCF_OK);
    if (st != ANCF_OK) printf("  %s\n", err);
    double worst = 0.0;
    for (int n = 1; n <= 20 && st == ANCF_OK; n++) {
        double k = n * M_PI / LEN;
        double ref = n / (2.0 * LEN) * sqrt(T / RHOA) * sqrt(1.0 + k * k * EI / T);
        double rel = (f[n - 1] - ref) / ref;
        worst = fabs(rel) > worst ? fabs(rel) : worst;
        if (n == 1 || n == 10 || n == 20 || n == 2 || n == 5 || n == 15)
            printf("  f%-2d = %.5f Hz, formula %.5f Hz, rel. error %+.2e\n", n, f[n - 1], ref, rel);
        RT_REL(f[n - 1], ref, 5e-3);
        /* tighter: the formula is exact for the linearised pinned beam-string; what remains is
         * the discretisation (~1e-5 at mode 20) and the bending taken per stress-free length
         * (EI/lambda0, 1.1e-3 of the 1 % bending share) */
        RT_REL(f[n - 1], ref, 1e-4);
    }
    printf("  largest relative error of the first 20: %.2e\n", worst);
    /* the figures quoted by ancf.md */
    RT_REL(f[0], 1.0143, 5e-3);
    RT_REL(f[9], 10.158, 5e-3);
    RT_REL(f[19], 20.40, 5e-3);
    ancfMeshDestroy(m);
}

/* Static sag under gravity with a constant horizontal tension H = 20 kN: left end pinned,
 * right end held at z = 0 and pulled along +x by a constant force H (a tensioning weight),
 * so that the horizontal tension is exactly H wherever the end comes to rest.  lambda0 =
 * 1/(1 + H/EA) keeps the span near 60 m.  w = rhoA g with g = 9.81 m/s^2 (13.24 N/m).
 * Compared with the catenary of the span found (x of the right end): the whole shape at 121
 * nodes within 0.5 % of the mid-span sag, and the sag itself with 0.2980 m of ancf.md. */
static void test_string_sag(void) {
    char err[ANCF_ERR_MAX];
    int w, ne = 120;
    const double g = 9.81;
    ancfMesh *m = wire(ne, 1.0 / (1.0 + T / EA), g, &w, err);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, w, ne), ANCF_FIX_Z, err, ANCF_ERR_MAX);
    ancfPoint end = {w, LEN};
    ancfMeshAddPointForce(m, end, T, 0.0, NULL, err, ANCF_ERR_MAX);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfStaticDef o = ancfDefaultStaticDef();
    o.loadSteps = 2;
    ancfStaticReport rep;
    ancfStatus st = ancfStaticSolve(m, &o, &rep, err, ANCF_ERR_MAX);
    RT_CHECK(st == ANCF_OK);
    RT_CHECK(rep.warnings == 0u);
    if (st != ANCF_OK) printf("  %s\n", err);
    double rEnd[2];
    ancfWireEval(m, end, rEnd, NULL, NULL, NULL, 0);
    double span = rEnd[0], a = T / (RHOA * g);
    double sagRef = a * (cosh(span / (2 * a)) - 1.0);
    double worst = 0.0, rMid[2];
    for (int k = 0; k <= ne; k++) {
        ancfPoint p = {w, ancfWireNodeS(m, w, k)};
        double r[2];
        ancfWireEval(m, p, r, NULL, NULL, NULL, 0);
        double zc = a * (cosh((r[0] - span / 2) / a) - cosh(span / (2 * a)));
        double d = fabs(r[1] - zc);
        worst = d > worst ? d : worst;
    }
    double sMid;
    RT_CHECK(ancfWireLocateX(m, w, span / 2, &sMid, NULL, 0) == ANCF_OK);
    ancfPoint pm = {w, sMid};
    ancfWireEval(m, pm, rMid, NULL, NULL, NULL, 0);
    printf("  span %.5f m, mid-span sag %.5f m, catenary %.5f m (ancf.md: 0.2980 m for 60 m); "
           "largest shape deviation %.2e m; %d Newton iterations, residual %.1e N\n",
           span, -rMid[1], sagRef, worst, rep.iterations, rep.residual);
    RT_REL(-rMid[1], sagRef, 5e-3);
    RT_NEAR(worst, 0.0, 5e-3 * sagRef);
    /* tighter: the catenary is inextensible, ours stretches by (T - H)/EA ~ 1e-5 along the
     * span; 1e-4 of the sag bounds that with margin */
    RT_NEAR(worst, 0.0, 1e-4 * sagRef);
    RT_REL(-rMid[1], 0.2980, 5e-3);
    ancfMeshDestroy(m);
}

/* Builds the 60 m contact wire under gravity (pinned ends, pre-tension T) hanging from a
 * rigid, fully fixed "messenger" at z = 1.2 m by tension-only droppers (k = 1e5 N/m,
 * en50318.md) at mid-span (free length 1.1 m) and, when two, at x = 25 m (free length
 * 1.18 m). */
static ancfMesh *hungWire(int droppers, int *w, ancfStaticReport *rep, ancfStatus *st) {
    char err[ANCF_ERR_MAX];
    int ne = 120;
    ancfMesh *m = wire(ne, 1.0 / (1.0 + T / EA), 9.81, w, err);
    double mx[2] = {0.0, LEN}, mz[2] = {1.2, 1.2};
    ancfWireDef md = ancfDefaultWireDef();
    md.nodeCount = 2;
    md.x = mx;
    md.z = mz;
    md.name = "messenger";
    int mw = -1;
    ancfMeshAddWire(m, &md, &mw, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, *w, 0), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, *w, ne), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, mw, 0), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, mw, 1), ANCF_FIX_ALL, err, ANCF_ERR_MAX);
    const double xs[2] = {30.0, 25.0}, l0[2] = {1.1, 1.18};
    for (int i = 0; i < droppers; i++) {
        ancfSpringDef sd = ancfDefaultSpringDef();
        sd.a = (ancfPoint){mw, xs[i]};
        sd.b = (ancfPoint){*w, xs[i]};
        sd.freeLength = l0[i];
        ancfMeshAddSpring(m, &sd, NULL, err, ANCF_ERR_MAX);
    }
    *st = ancfMeshFinalize(m, err, ANCF_ERR_MAX);
    ancfStaticDef sdef = ancfDefaultStaticDef();
    if (*st == ANCF_OK) *st = ancfStaticSolve(m, &sdef, rep, err, ANCF_ERR_MAX);
    if (*st != ANCF_OK) printf("  %s\n", err);
    return m;
}

/* Active set of tension-only springs.  The dropper at 25 m starts taut (the straight wire is
 * 1.2 m below the messenger) and must end slack once the mid-span dropper has lifted the
 * wire: the solution must equal, to 1e-9 m, that of the mesh without it.  The mid-span
 * dropper force against linear string theory: z_mid = -wL^2/(8T) + F L/(4T) and
 * F = k (1.2 - z_mid - 1.1) with the horizontal tension H found; bending (sqrt(EI/T) =
 * 0.1 m against the 30 m half span) changes F by ~0.3 % and the slopes (< 0.03) by less,
 * so the tolerance is 0.5 %. */
static void test_dropper_active_set(void) {
    int w1, w2;
    ancfStaticReport r1, r2;
    ancfStatus s1, s2;
    ancfMesh *m2 = hungWire(2, &w2, &r2, &s2);
    ancfMesh *m1 = hungWire(1, &w1, &r1, &s1);
    RT_CHECK(s1 == ANCF_OK && s2 == ANCF_OK);
    RT_CHECK(r2.slackSprings == 1);
    RT_CHECK(r2.activeSetSweeps >= 2);
    /* the second sweep is what ANCF_WARN_ACTIVE_SET reports; the one-dropper mesh needs none */
    RT_CHECK(r2.warnings == 1u << ANCF_WARN_ACTIVE_SET);
    RT_CHECK(r1.warnings == 0u);
    double len, F, F2;
    ancfSpringState(m2, 0, &len, &F);
    ancfSpringState(m2, 1, NULL, &F2);
    RT_CHECK(F2 == 0.0);
    double worst = 0.0;
    for (int k = 0; k <= 120; k++) {
        ancfPoint p = {w1, ancfWireNodeS(m1, w1, k)};
        double ra[2], rb[2];
        ancfWireEval(m1, p, ra, NULL, NULL, NULL, 0);
        ancfWireEval(m2, p, rb, NULL, NULL, NULL, 0);
        worst = fmax(worst, fabs(ra[1] - rb[1]));
    }
    /* the tension is not 20 kN any more: lifting and sagging stretch the pinned wire.  The
     * horizontal tension H (constant along the span under vertical loads) from the strain
     * eps = |r'|/lambda0 - 1 at s = 5 m */
    double t[2], lam0 = 1.0 / (1.0 + T / EA);
    ancfWireEval(m1, (ancfPoint){w1, 5.0}, NULL, t, NULL, NULL, 0);
    double nt = hypot(t[0], t[1]), H = EA * (nt / lam0 - 1.0) * t[0] / nt;
    double w = RHOA * 9.81, k = 1e5;
    double Fref = k * (0.1 + w * LEN * LEN / (8 * H)) / (1.0 + k * LEN / (4 * H));
    printf("  horizontal tension %.1f N\n", H);
    printf("  mid dropper %.2f N (string theory %.2f N), length %.5f m; the other slack; "
           "%d sweeps, %d iterations; difference to the one-dropper mesh %.1e m\n",
           F, Fref, len, r2.activeSetSweeps, r2.iterations, worst);
    RT_REL(F, Fref, 0.005);
    RT_NEAR(worst, 0.0, 1e-9);
    ancfMeshDestroy(m1);
    ancfMeshDestroy(m2);
}

/* Point mass and ground spring at mid-span of the pinned string (gravity off).
 * Static: a preload F = 100 N up on a ground spring kz = 2000 N/m (anchor at the wire)
 * lifts mid-span by F/(4T/L + kz) (string theory); the wire's bending stiffens the kink by
 * 2 sqrt(EI/T)/L = 0.33 % of the string part, so the tolerance is 0.5 %.
 * Modal: with a mass M = 20 kg added there, the first (symmetric) mode of the string obeys
 * tan(kL/2) = 2 T k/(M omega^2 - kz), omega = k sqrt(T/rhoA); same tolerance. */
static void test_point_mass_ground_spring(void) {
    char err[ANCF_ERR_MAX];
    int w, ne = 120;
    const double M = 20.0, KZ = 2000.0, F = 100.0;
    ancfMesh *m = wire(ne, 1.0 / (1.0 + T / EA), 0.0, &w, err);
    ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfMeshFixNode(m, ancfWireNode(m, w, ne), ANCF_FIX_POSITION, err, ANCF_ERR_MAX);
    ancfPoint mid = {w, LEN / 2};
    RT_CHECK(ancfMeshAddPointMass(m, mid, M, NULL, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfGroundSpringDef gd = ancfDefaultGroundSpringDef();
    gd.p = mid;
    gd.anchorX = LEN / 2;
    gd.kz = KZ;
    gd.preloadZ = F;
    int gs = -1;
    ancfMeshAddGroundSpring(m, &gd, &gs, err, ANCF_ERR_MAX);
    RT_CHECK(gs == 0);
    RT_CHECK(ancfMeshFinalize(m, err, ANCF_ERR_MAX) == ANCF_OK);
    ancfStaticReport rep;
    ancfStaticDef sdef = ancfDefaultStaticDef();
    RT_CHECK(ancfStaticSolve(m, &sdef, &rep, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(rep.warnings == 0u);
    double r[2], fg[2];
    ancfWireEval(m, mid, r, NULL, NULL, NULL, 0);
    ancfGroundSpringForce(m, gs, fg);
    double dRef = F / (4 * T / LEN + KZ);
    printf("  preload lift %.6f m (string theory %.6f m), ground spring force %.3f N\n", r[1], dRef,
           fg[1]);
    RT_REL(r[1], dRef, 5e-3);
    RT_NEAR(fg[1], F - KZ * r[1], 1e-9);
    /* first frequency with the mass, about the lifted state (same for a linear string) */
    double f[1];
    RT_CHECK(ancfModalAnalysis(m, 1, f, NULL, err, ANCF_ERR_MAX) == ANCF_OK);
    /* g(k) = tan(kL/2) (M w^2 - kz) - 2 T k.  Here M w^2 < kz up to k = 0.082 1/m, so the
     * spring wins and the root lies in (pi/L, 2 pi/L), where g falls from +inf to -2 T k */
    double c = sqrt(T / RHOA), lo = M_PI / LEN * (1 + 1e-12), hi = 2 * M_PI / LEN * (1 - 1e-12);
    for (int it = 0; it < 200; it++) {
        double k = 0.5 * (lo + hi), om = k * c;
        double g = tan(k * LEN / 2) * (M * om * om - KZ) - 2 * T * k;
        if (g > 0)
            lo = k;
        else
            hi = k;
    }
    double fRef = 0.5 * (lo + hi) * c / (2 * M_PI);
    printf("  first frequency with %.0f kg and %.0f N/m at mid-span %.5f Hz (string %.5f Hz)\n", M,
           KZ, f[0], fRef);
    RT_REL(f[0], fRef, 5e-3);
    ancfMeshDestroy(m);
}

/* Newton's quadratic convergence checks the assembled tangent (elements, a taut dropper's
 * k n n^T + f/d (I - n n^T), fixings): from the equilibrium of the two-dropper mesh, shifted
 * by 5 mm, each residual below 10 N must fall to less than 1e-2 of itself in one iteration
 * until the tolerance is reached (a tangent missing a term converges linearly, at ratios of
 * 0.1 or worse).  Residuals are read from the solver's log lines. */
static double logged[64];
static int nLogged = 0;
static void captureLog(void *user, const char *line) {
    (void)user;
    const char *p = strstr(line, "residual ");
    if (p && nLogged < 64) logged[nLogged++] = atof(p + 9);
}

static void test_newton_quadratic(void) {
    int w;
    ancfStaticReport rep;
    ancfStatus st;
    char err[ANCF_ERR_MAX];
    ancfMesh *m = hungWire(2, &w, &rep, &st);
    RT_CHECK(st == ANCF_OK);
    int n = 4 * ancfMeshNodeCount(m);
    double *q = malloc((size_t)n * sizeof(double));
    ancfMeshGetState(m, q, NULL);
    for (int k = 1; k < 120; k++)
        q[4 * k + 1] += 0.005 * sin(0.1 * k); /* contact wire z */
    ancfMeshSetState(m, q, NULL, err, ANCF_ERR_MAX);
    ancfMeshSetLog(m, captureLog, NULL);
    ancfStaticDef o = ancfDefaultStaticDef();
    RT_CHECK(ancfStaticSolve(m, &o, &rep, err, ANCF_ERR_MAX) == ANCF_OK);
    RT_CHECK(rep.warnings == 0u);
    int ok = nLogged >= 3;
    printf("  residuals:");
    for (int i = 0; i < nLogged; i++)
        printf(" %.1e", logged[i]);
    printf(" N\n");
    for (int i = 0; i + 1 < nLogged; i++)
        if (logged[i] < 10.0 && logged[i + 1] > o.tolResidual && logged[i + 1] > 1e-2 * logged[i])
            ok = 0;
    RT_CHECK(ok);
    free(q);
    ancfMeshDestroy(m);
}

int main(int argc, char **argv) {
    RT_RUN(test_string_frequencies);
    RT_RUN(test_string_sag);
    RT_RUN(test_dropper_active_set);
    RT_RUN(test_point_mass_ground_spring);
    RT_RUN(test_newton_quadratic);
    return rtFinish();
}
