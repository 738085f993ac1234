/* formfind.c - static form finding of a simple catenary, and its static elasticity.
 *
 * Goal: under gravity the contact wire sits at its design height z_d(x) (contact wire height
 * minus the pre-sag law) at every dropper and support, the droppers are vertical, and each
 * element's stress-free length matches its static tension (en50318.md, modelling lessons).
 *
 * Three stages, each solved with the full nonlinear ANCF model (bending included):
 *  1. Contact wire alone, held at z_d at every dropper and interior support by very stiff
 *     vertical springs.  Their forces are what each dropper and steady arm must carry.
 *     First guess: between held points a cable under its weight w = rhoA g and horizontal
 *     tension H is the parabola z = z_a + (z_b - z_a) t + w/(2H) (x - x_a)(x_b - x) (the
 *     small-sag catenary, ancf.md item 4), axial force N = H sqrt(1 + z'^2), pre-stretch
 *     lambda0 = 1/(1 + N/EA) (ancf.h).
 *  2. Messenger alone under those dropper forces (point loads) and its weight, held at its
 *     supports.  First guess per span: z = z_s - M(x)/H with M the bending moment of a
 *     simply supported beam under the same loads (cable theorem).  Gives the messenger's
 *     shape, hence the dropper lengths, and the support reactions.
 *  In both stages the first-guess pre-stretch is then refined so that the solved nodes sit
 *  at their design x (no along-track drift: droppers stay vertical), see solveWithoutDrift.
 *  3. Full model: both wires in the states of stages 1-2 with the same stress-free element
 *     lengths, droppers of free length (distance - F/k), steady arms and spring supports
 *     preloaded with the stage forces.  Solved statically; the remaining height errors
 *     (the coupling of the wires through the slightly tilted droppers, the holding springs'
 *     1 um give) are corrected by passes that shift each dropper's free length by its
 *     error and each steady-arm preload by its error times a lower estimate of the local
 *     stiffness, until formTolerance is met. */
#include "catenary_internal.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Stiffness of the temporary holding springs of stages 1-2 [N/m]: a 100 N reaction moves
 * the held point by 1 um, while EA/l = 3.5e7 N/m keeps the matrix well conditioned. */
#define HOLD_K 1.0e8

/* Prefixes err (already filled by a callee) with the stage that failed. */
static void prefixErr(char *err, size_t errSize, const char *stage) {
    char pre[160];
    snprintf(pre, sizeof pre, "form finding, %s: ", stage);
    ancf_prefix_error(err, errSize, pre);
}

/* Residual tolerance of the static solves [N].  Far below anything physical (a 10 mg weight
 * moves the contact wire by ~3e-8 m), and above the round-off floor of a few hundred metres
 * of wire: the strain of an element is formed from absolute nodal x, which leaves ~1e-13 in
 * |r'| and EA * 1e-13 = 2e-6 N in the residual at x = 150 m (the library default, 1e-6 N, is
 * raised to that floor by the solver itself). */
#define STATIC_TOL 1.0e-4

/* Static solve from the current state; when Newton fails from there, retries from the same
 * start with load stepping. */
static ancfStatus solveStatic(ancfMesh *m, const ancfPointLoad *loads, int nloads, int *iters,
                              double *residual, unsigned *warnings, char *err, size_t errSize) {
    int nq = 4 * ancfMeshNodeCount(m);
    double *q0 = malloc(sizeof(double) * nq);
    if (!q0) {
        ancf_set_error(err, errSize, "out of memory");
        return ANCF_ENOMEM;
    }
    ancfMeshGetState(m, q0, NULL);
    ancfStaticDef opt = ancfDefaultStaticDef();
    opt.loads = loads;
    opt.loadCount = nloads;
    opt.tolResidual = STATIC_TOL;
    ancfStaticReport rep;
    ancfStatus s = ancfStaticSolve(m, &opt, &rep, err, errSize);
    if (iters) *iters += rep.iterations;
    if (s == ANCF_ENOCONV || s == ANCF_ENAN) {
        ancfMeshSetState(m, q0, NULL, NULL, 0);
        opt.loadSteps = 10;
        opt.maxIterations = 100;
        s = ancfStaticSolve(m, &opt, &rep, err, errSize);
        if (iters) *iters += rep.iterations;
    }
    if (residual) *residual = rep.residual;
    if (warnings && s == ANCF_OK) *warnings |= rep.warnings;
    free(q0);
    return s;
}

/* Wire creation from per-node positions and slopes dr/ds; *wire receives its index. */
static ancfStatus addWire(ancfMesh *m, int n, const double *x, const double *z, const double *tx,
                          const double *tz, const double *lam0, const ancfCatenaryWire *w,
                          const char *name, int *wire, char *err, size_t errSize) {
    ancfWireDef wd = ancfDefaultWireDef();
    wd.nodeCount = n;
    wd.x = x;
    wd.z = z;
    wd.slopeX = tx;
    wd.slopeZ = tz;
    wd.material.EA = w->EA;
    wd.material.EI = w->EI;
    wd.material.rhoA = w->rhoA;
    wd.material.alpha = w->alpha;
    wd.material.beta = w->beta;
    wd.elementLambda0 = lam0;
    wd.name = name;
    return ancfMeshAddWire(m, &wd, wire, err, errSize);
}

/* Fixes the ends of a wire and, for weight tensioning, adds the tension force at the right
 * end.  Returns ANCF_OK or the mesh's error. */
static ancfStatus fixEnds(ancfMesh *m, int wire, int n, const ancfCatenaryDef *d, double H,
                          char *err, size_t errSize) {
    int first = ancfWireNode(m, wire, 0), last = ancfWireNode(m, wire, n - 1);
    ancfStatus s = ancfMeshFixNode(m, first, ANCF_FIX_POSITION, err, errSize);
    if (s != ANCF_OK) return s;
    if (d->ends == ANCF_CAT_ENDS_FIXED)
        return ancfMeshFixNode(m, last, ANCF_FIX_POSITION, err, errSize);
    s = ancfMeshFixNode(m, last, ANCF_FIX_Z, err, errSize);
    if (s != ANCF_OK) return s;
    ancfPoint p = {wire, ancfWireLength(m, wire)};
    return ancfMeshAddPointForce(m, p, H, 0.0, NULL, err, errSize);
}

/* Vertical ground spring at node k of a wire; *gs receives its index. */
static ancfStatus addGround(ancfMesh *m, int wire, int k, double ax, double az, double kz,
                            double cz, double preload, int *gs, char *err, size_t errSize) {
    ancfGroundSpringDef g = ancfDefaultGroundSpringDef();
    g.p.wire = wire;
    g.p.s = ancfWireNodeS(m, wire, k);
    g.anchorX = ax;
    g.anchorZ = az;
    g.kx = 0.0;
    g.kz = kz;
    g.cx = 0.0;
    g.cz = cz;
    g.preloadX = 0.0;
    g.preloadZ = preload;
    return ancfMeshAddGroundSpring(m, &g, gs, err, errSize);
}

/* A point mass at node k of a wire when mass > 0. */
static ancfStatus addMass(ancfMesh *m, int wire, int k, double mass, char *err, size_t errSize) {
    if (!(mass > 0)) return ANCF_OK;
    ancfPoint p = {wire, ancfWireNodeS(m, wire, k)};
    return ancfMeshAddPointMass(m, p, mass, NULL, err, errSize);
}

/* Copies one wire's coordinates out of a mesh state (4 per node). */
/* Vertical force [N] a ground spring puts on its wire (the holding force of a stage). */
static double groundForceZ(const ancfMesh *m, int gs) {
    double f[2];
    ancfGroundSpringForce(m, gs, f);
    return f[1];
}

static void getWireState(const ancfMesh *m, int wire, int n, const double *q, double *qw) {
    for (int k = 0; k < n; k++)
        memcpy(qw + 4 * k, q + 4 * ancfWireNode(m, wire, k), 4 * sizeof(double));
}

/* Stress-free length of each element of a wire: lambda0 * reference length. */
static void freeLengths(const ancfMesh *m, int wire, int n, const double *lam0, double *Lf) {
    for (int j = 0; j + 1 < n; j++)
        Lf[j] = lam0[j] * (ancfWireNodeS(m, wire, j + 1) - ancfWireNodeS(m, wire, j));
}

typedef struct Work {
    int n;                         /* nodes per wire */
    double *x, *z, *tx, *tz, *lam; /* first guess of one wire: n, n, n, n, n-1 */
    double *qc, *qm;               /* stage results: contact wire and messenger, 4n each */
    double *Lfc, *Lfm;             /* stress-free element lengths, n-1 each */
    double *Fd; /* nDroppers: upward force each dropper puts on the contact wire */
    double *Rs; /* spans+1: upward force of the steady arm at each support */
    double *Rm; /* spans+1: upward reaction of each messenger support */
    double *P;  /* n: downward point load on the messenger at each node */
    int *held;  /* n: 1 when the node is held (support or dropper) */
} Work;

static void freeWork(Work *w) {
    free(w->x);
    free(w->z);
    free(w->tx);
    free(w->tz);
    free(w->lam);
    free(w->qc);
    free(w->qm);
    free(w->Lfc);
    free(w->Lfm);
    free(w->Fd);
    free(w->Rs);
    free(w->Rm);
    free(w->P);
    free(w->held);
}

/* Unit tangents and pre-stretch from the slope z' of the first guess. */
static void tangentsAndStretch(Work *w, const double *zpNode, const double *zpMid,
                               const ancfCatenaryWire *wd) {
    for (int k = 0; k < w->n; k++) {
        double r = sqrt(1.0 + zpNode[k] * zpNode[k]);
        w->tx[k] = 1.0 / r;
        w->tz[k] = zpNode[k] / r;
    }
    for (int j = 0; j + 1 < w->n; j++) {
        double N = wd->tension * sqrt(1.0 + zpMid[j] * zpMid[j]); /* axial force [N] */
        w->lam[j] = 1.0 / (1.0 + N / wd->EA);
    }
}

/* Along-track drift correction of a stage model: the node x positions of the solved state
 * move a little from the design x when the first-guess pre-stretch does not match the
 * solved tension exactly.  At fixed tension an element's length scales with its stress-free
 * length, so lambda0_j *= (design chord / solved chord) pulls the nodes back; a few passes
 * bring the drift below DRIFT_TOL. */
#define DRIFT_TOL 1.0e-6 /* [m] */
#define DRIFT_PASSES 8

static ancfStatus solveWithoutDrift(ancfMesh *m, int wire, int n, const double *xDesign,
                                    double *lam, int *iters, unsigned *warnings, char *err,
                                    size_t errSize) {
    int nq = 4 * ancfMeshNodeCount(m);
    double *q = malloc(sizeof(double) * nq);
    if (!q) {
        ancf_set_error(err, errSize, "out of memory");
        return ANCF_ENOMEM;
    }
    ancfStatus s = solveStatic(m, NULL, 0, iters, NULL, warnings, err, errSize);
    for (int pass = 0; s == ANCF_OK && pass < DRIFT_PASSES; pass++) {
        ancfMeshGetState(m, q, NULL);
        double drift = 0.0;
        for (int k = 0; k < n; k++) {
            double dx = q[4 * ancfWireNode(m, wire, k)] - xDesign[k];
            if (fabs(dx) > drift) drift = fabs(dx);
        }
        if (drift <= DRIFT_TOL) break;
        for (int j = 0; s == ANCF_OK && j + 1 < n; j++) {
            const double *a = q + 4 * ancfWireNode(m, wire, j),
                         *b = q + 4 * ancfWireNode(m, wire, j + 1);
            double dz = b[1] - a[1];
            double now = hypot(b[0] - a[0], dz), want = hypot(xDesign[j + 1] - xDesign[j], dz);
            lam[j] *= want / now;
            s = ancfMeshSetElementLambda0(m, wire, j, lam[j], err, errSize);
        }
        if (s == ANCF_OK) s = solveStatic(m, NULL, 0, iters, NULL, warnings, err, errSize);
    }
    free(q);
    return s;
}

/* One stage of form finding on a built mesh: finalise it, solve it without along-track
 * drift, and read the wire's state (qw, 4 n) and its elements' free lengths (Lf, n - 1). */
static ancfStatus solveStage(ancfMesh *m, int wire, int n, const double *xDesign, double *lam,
                             int *iters, unsigned *warnings, double *qw, double *Lf, char *err,
                             size_t errSize) {
    ancfStatus s = ancfMeshFinalize(m, err, errSize);
    if (s == ANCF_OK)
        s = solveWithoutDrift(m, wire, n, xDesign, lam, iters, warnings, err, errSize);
    if (s != ANCF_OK) return s;
    double *qall = malloc(sizeof(double) * 4 * ancfMeshNodeCount(m));
    if (!qall) {
        ancf_set_error(err, errSize, "out of memory");
        return ANCF_ENOMEM;
    }
    ancfMeshGetState(m, qall, NULL);
    getWireState(m, wire, n, qall, qw);
    free(qall);
    freeLengths(m, wire, n, lam, Lf);
    return ANCF_OK;
}

/* The one-wire mesh of stages 1 and 2: the wire wd at the shape of w (x at the design
 * positions; slopes and stretch from zpN, zpM, which this frees), under gravity, its ends
 * fixed and tensioned by wd's tension, and gs: count holding-spring indices, all -1.  On
 * failure the caller still ends with stageEnd (it frees what was made). */
static ancfStatus stageBegin(const ancfCatenary *c, Work *w, double *zpN, double *zpM,
                             const ancfCatenaryWire *wd, const char *name, int count, ancfMesh **m,
                             int *wire, int **gs, char *err, size_t errSize) {
    int n = w->n;
    for (int k = 0; k < n; k++)
        w->x[k] = c->nodeX[k];
    tangentsAndStretch(w, zpN, zpM, wd);
    free(zpN);
    free(zpM);
    ancfStatus s = ancfMeshCreate(m, err, errSize);
    if (s != ANCF_OK) return s;
    *gs = malloc(sizeof(int) * count);
    if (!*gs) {
        ancf_set_error(err, errSize, "out of memory");
        return ANCF_ENOMEM;
    }
    for (int k = 0; k < count; k++)
        (*gs)[k] = -1;
    if ((s = ancfMeshSetGravity(*m, c->def.gravity, err, errSize)) != ANCF_OK) return s;
    if ((s = addWire(*m, n, w->x, w->z, w->tx, w->tz, w->lam, wd, name, wire, err, errSize)) !=
        ANCF_OK)
        return s;
    return fixEnds(*m, *wire, n, &c->def, wd->tension, err, errSize);
}

/* The end of stages 1 and 2: names the stage in a failure's message, frees its mesh. */
static ancfStatus stageEnd(ancfStatus s, const char *stage, ancfMesh *m, int *gs, char *err,
                           size_t errSize) {
    if (s != ANCF_OK) prefixErr(err, errSize, stage);
    free(gs);
    ancfMeshDestroy(m);
    return s;
}

/* --- stage 1: the contact wire held at its design heights -------------------------------- */

static ancfStatus stage1(ancfCatenary *c, Work *w, int *iters, char *err, size_t errSize) {
    const ancfCatenaryDef *d = &c->def;
    const ancfCatenaryWire *cw = &d->contactWire;
    int n = w->n;
    double q = cw->rhoA * d->gravity / (2.0 * cw->tension); /* w/(2H) [1/m] */
    double *zpN = calloc(n, sizeof(double)), *zpM = calloc(n, sizeof(double));
    if (!zpN || !zpM) {
        free(zpN);
        free(zpM);
        ancf_set_error(err, errSize, "out of memory");
        return ANCF_ENOMEM;
    }
    /* parabolic segments between consecutive held nodes (node 0 and n-1 are held) */
    int a = 0;
    for (int b = 1; b < n; b++) {
        if (!w->held[b]) continue;
        double xa = c->nodeX[a], xb = c->nodeX[b], L = xb - xa;
        double za = ancf_cat_design_height(c, xa), zb = ancf_cat_design_height(c, xb);
        double chord = (zb - za) / L;
        for (int k = a; k <= b; k++) {
            double x = c->nodeX[k];
            w->z[k] = za + chord * (x - xa) + q * (x - xa) * (xb - x);
            double zp = chord + q * (xa + xb - 2.0 * x);
            /* a held node is a kink: average the slopes of both sides */
            zpN[k] = (k == a && a > 0) ? 0.5 * (zpN[k] + zp) : zp;
            if (k < b) {
                double xm = 0.5 * (x + c->nodeX[k + 1]);
                zpM[k] = chord + q * (xa + xb - 2.0 * xm);
            }
        }
        a = b;
    }
    ancfMesh *m = NULL;
    int wire = -1, *gs = NULL, nd = c->nDroppers, spans = c->spans;
    ancfStatus s =
        stageBegin(c, w, zpN, zpM, cw, "contact wire (stage 1)", n, &m, &wire, &gs, err, errSize);
    if (s != ANCF_OK) goto done;
    for (int k = 1; k + 1 < n; k++) {
        if (!w->held[k]) continue;
        if ((s = addGround(m, wire, k, w->x[k], ancf_cat_design_height(c, w->x[k]), HOLD_K, 0.0,
                           0.0, &gs[k], err, errSize)) != ANCF_OK)
            goto done;
    }
    /* the masses the contact wire carries in the full model */
    for (int i = 0; i < nd; i++)
        if ((s = addMass(m, wire, c->dropperNode[i], d->contactClampMass + 0.5 * d->dropperMass,
                         err, errSize)) != ANCF_OK)
            goto done;
    for (int i = 1; i < spans; i++)
        if ((s = addMass(m, wire, c->supportNode[i], d->steadyArmMass, err, errSize)) != ANCF_OK)
            goto done;
    if ((s = solveStage(m, wire, n, c->nodeX, w->lam, iters, &c->report.warnings, w->qc, w->Lfc,
                        err, errSize)) != ANCF_OK)
        goto done;
    for (int i = 0; i < nd; i++)
        w->Fd[i] = groundForceZ(m, gs[c->dropperNode[i]]);
    for (int i = 1; i < spans; i++)
        w->Rs[i] = groundForceZ(m, gs[c->supportNode[i]]);
done:
    return stageEnd(s, "stage 1 (contact wire held at its design heights)", m, gs, err, errSize);
}

/* --- stage 2: the messenger under the dropper forces ------------------------------------ */

static ancfStatus stage2(ancfCatenary *c, Work *w, int *iters, char *err, size_t errSize) {
    const ancfCatenaryDef *d = &c->def;
    const ancfCatenaryWire *mwd = &d->messengerWire;
    int n = w->n, nd = c->nDroppers, spans = c->spans;
    double g = d->gravity, wq = mwd->rhoA * g, H = mwd->tension;
    double zs = d->contactWireHeight + d->encumbrance;
    double mAttach = d->messengerClampMass + 0.5 * d->dropperMass;

    /* downward load at each node: dropper force plus the weight of what hangs there */
    for (int k = 0; k < n; k++)
        w->P[k] = 0.0;
    for (int i = 0; i < nd; i++)
        w->P[c->dropperNode[i]] = w->Fd[i] + mAttach * g;

    double *zpN = calloc(n, sizeof(double)), *zpM = calloc(n, sizeof(double));
    if (!zpN || !zpM) {
        free(zpN);
        free(zpM);
        ancf_set_error(err, errSize, "out of memory");
        return ANCF_ENOMEM;
    }
    /* z = zs - M/H, z' = -V/H per span (supports at equal height): M and V of a simply
     * supported beam under the weight wq and the point loads P */
    for (int i = 0; i < spans; i++) {
        int ka = c->supportNode[i], kb = c->supportNode[i + 1];
        double xa = c->nodeX[ka], xb = c->nodeX[kb], L = xb - xa;
        double Va = 0.5 * wq * L; /* left reaction */
        for (int j = ka + 1; j < kb; j++)
            Va += w->P[j] * (xb - c->nodeX[j]) / L;
        for (int k = ka; k <= kb; k++) {
            double x = c->nodeX[k];
            double M = Va * (x - xa) - 0.5 * wq * (x - xa) * (x - xa);
            double Vl = Va - wq * (x - xa); /* shear just left of x */
            for (int j = ka + 1; j < k; j++) {
                M -= w->P[j] * (x - c->nodeX[j]);
                Vl -= w->P[j];
            }
            double Vr = (k > ka && k < kb) ? Vl - w->P[k] : Vl; /* just right of x */
            w->z[k] = zs - M / H;
            if (k == ka)
                zpN[k] = (i == 0) ? -Vr / H : 0.5 * (zpN[k] - Vr / H);
            else if (k == kb)
                zpN[k] = -Vl / H;
            else
                zpN[k] = -0.5 * (Vl + Vr) / H;
            if (k < kb) zpM[k] = -(Vr - 0.5 * wq * (c->nodeX[k + 1] - x)) / H;
        }
    }
    ancfMesh *m = NULL;
    int wire = -1, *gs = NULL;
    ancfStatus s = stageBegin(c, w, zpN, zpM, mwd, "messenger (stage 2)", spans + 1, &m, &wire, &gs,
                              err, errSize);
    if (s != ANCF_OK) goto done;
    for (int i = 1; i < spans; i++) {
        int k = c->supportNode[i];
        if ((s = addGround(m, wire, k, w->x[k], zs, HOLD_K, 0.0, 0.0, &gs[i], err, errSize)) !=
            ANCF_OK)
            goto done;
    }
    for (int i = 0; i < nd; i++) {
        int k = c->dropperNode[i];
        ancfPoint p = {wire, ancfWireNodeS(m, wire, k)};
        if ((s = ancfMeshAddPointForce(m, p, 0.0, -w->Fd[i], NULL, err, errSize)) != ANCF_OK)
            goto done;
        if ((s = addMass(m, wire, k, mAttach, err, errSize)) != ANCF_OK) goto done;
    }
    if ((s = solveStage(m, wire, n, c->nodeX, w->lam, iters, &c->report.warnings, w->qm, w->Lfm,
                        err, errSize)) != ANCF_OK)
        goto done;
    for (int i = 1; i < spans; i++)
        w->Rm[i] = groundForceZ(m, gs[i]);
done:
    return stageEnd(s, "stage 2 (messenger under the dropper forces)", m, gs, err, errSize);
}

/* --- stage 3: the full model ----------------------------------------------------------- */

/* Contact wire height errors at droppers (errD) and supports (errS), dropper tilt, forces
 * and slackness of the current state, into the report. */
static ancfStatus measure(ancfCatenary *c, double *errD, double *errS, char *err, size_t errSize) {
    ancfMesh *m = c->mesh;
    ancfCatenaryReport *r = &c->report;
    r->maxHeightError = 0.0;
    r->maxDropperTilt = 0.0;
    r->compressedDroppers = 0;
    r->minDropperForce = r->minDropperLength = INFINITY;
    r->maxDropperForce = r->maxDropperLength = -INFINITY;
    for (int i = 0; i < c->nDroppers; i++) {
        ancfCatenaryDropper *dr = &c->droppers[i];
        double rc[2], rm[2], len, f;
        ancfPoint pc = {c->cw, dr->sContact}, pm = {c->mw, dr->sMessenger};
        if (ancfWireEval(m, pc, rc, NULL, NULL, NULL, 0) != ANCF_OK ||
            ancfWireEval(m, pm, rm, NULL, NULL, NULL, 0) != ANCF_OK) {
            ancf_set_error(err, errSize, "cannot evaluate dropper %d", i);
            return ANCF_EINVAL;
        }
        errD[i] = rc[1] - dr->designHeight;
        if (fabs(errD[i]) > r->maxHeightError) r->maxHeightError = fabs(errD[i]);
        if (fabs(rm[0] - rc[0]) > r->maxDropperTilt) r->maxDropperTilt = fabs(rm[0] - rc[0]);
        ancfSpringState(m, dr->spring, &len, &f);
        dr->staticForce = f;
        if (len < dr->freeLength) r->compressedDroppers++;
        if (f < r->minDropperForce) r->minDropperForce = f;
        if (f > r->maxDropperForce) r->maxDropperForce = f;
        if (dr->freeLength < r->minDropperLength) r->minDropperLength = dr->freeLength;
        if (dr->freeLength > r->maxDropperLength) r->maxDropperLength = dr->freeLength;
        if (!isfinite(errD[i]) || !isfinite(f)) {
            ancf_set_error(err, errSize, "NaN at dropper %d (x = %.3f m)", i, dr->x);
            return ANCF_ENAN;
        }
    }
    for (int i = 0; i <= c->spans; i++) {
        double rc[2];
        ancfPoint pc = {c->cw, c->cwS[c->supportNode[i]]};
        if (ancfWireEval(m, pc, rc, NULL, NULL, NULL, 0) != ANCF_OK) {
            ancf_set_error(err, errSize, "cannot evaluate support %d", i);
            return ANCF_EINVAL;
        }
        errS[i] = rc[1] - ancf_cat_design_height(c, c->supportX[i]);
        if (!isfinite(errS[i])) {
            ancf_set_error(err, errSize, "NaN at support %d (x = %.3f m)", i, c->supportX[i]);
            return ANCF_ENAN;
        }
        if (fabs(errS[i]) > r->maxHeightError) r->maxHeightError = fabs(errS[i]);
    }
    if (c->nDroppers == 0)
        r->minDropperForce = r->maxDropperForce = r->minDropperLength = r->maxDropperLength = 0.0;
    return ANCF_OK;
}

/* Builds the full mesh into c->mesh from the stage results. */
static ancfStatus buildFull(ancfCatenary *c, Work *w, char *err, size_t errSize) {
    const ancfCatenaryDef *d = &c->def;
    int n = w->n, nd = c->nDroppers, spans = c->spans;
    double zs = d->contactWireHeight + d->encumbrance;
    ancfStatus s = ancfMeshCreate(&c->mesh, err, errSize);
    if (s != ANCF_OK) return s;
    ancfMesh *m = c->mesh;
    if ((s = ancfMeshSetGravity(m, d->gravity, err, errSize)) != ANCF_OK) return s;

    /* both wires in their stage states (the held messenger supports exactly at zs) */
    for (int k = 0; k < n; k++) {
        w->x[k] = w->qc[4 * k];
        w->z[k] = w->qc[4 * k + 1];
        w->tx[k] = w->qc[4 * k + 2];
        w->tz[k] = w->qc[4 * k + 3];
    }
    if ((s = addWire(m, n, w->x, w->z, w->tx, w->tz, NULL, &d->contactWire, "contact wire", &c->cw,
                     err, errSize)) != ANCF_OK)
        return s;
    for (int k = 0; k < n; k++) {
        w->x[k] = w->qm[4 * k];
        w->z[k] = w->qm[4 * k + 1];
        w->tx[k] = w->qm[4 * k + 2];
        w->tz[k] = w->qm[4 * k + 3];
    }
    if (d->messengerSupport == ANCF_CAT_SUPPORT_FIXED)
        for (int i = 1; i < spans; i++)
            w->z[c->supportNode[i]] = zs;
    if ((s = addWire(m, n, w->x, w->z, w->tx, w->tz, NULL, &d->messengerWire, "messenger", &c->mw,
                     err, errSize)) != ANCF_OK)
        return s;
    for (int k = 0; k < n; k++)
        c->cwS[k] = ancfWireNodeS(m, c->cw, k);

    if ((s = fixEnds(m, c->cw, n, d, d->contactWire.tension, err, errSize)) != ANCF_OK) return s;
    if ((s = fixEnds(m, c->mw, n, d, d->messengerWire.tension, err, errSize)) != ANCF_OK) return s;

    /* interior supports: steady arm on the contact wire, messenger support */
    for (int i = 1; i < spans; i++) {
        int k = c->supportNode[i];
        c->steadyArmPreload[i] = w->Rs[i];
        if ((s = addGround(m, c->cw, k, c->nodeX[k], ancf_cat_design_height(c, c->nodeX[k]),
                           d->steadyArmStiffness, d->steadyArmDamping, w->Rs[i], &c->steadyArm[i],
                           err, errSize)) != ANCF_OK)
            return s;
        if ((s = addMass(m, c->cw, k, d->steadyArmMass, err, errSize)) != ANCF_OK) return s;
        c->msgSupportPreload[i] = w->Rm[i];
        if (d->messengerSupport == ANCF_CAT_SUPPORT_FIXED) {
            if ((s = ancfMeshFixNode(m, ancfWireNode(m, c->mw, k), ANCF_FIX_Z, err, errSize)) !=
                ANCF_OK)
                return s;
        } else {
            if ((s = addGround(m, c->mw, k, c->nodeX[k], zs, d->messengerSupportStiffness,
                               d->messengerSupportDamping, w->Rm[i], &c->msgSupport[i], err,
                               errSize)) != ANCF_OK)
                return s;
        }
    }

    /* droppers: free length = static length - F/k, so they carry the stage-1 forces */
    for (int i = 0; i < nd; i++) {
        int k = c->dropperNode[i];
        ancfCatenaryDropper *dr = &c->droppers[i];
        dr->span = i / d->droppersPerSpan;
        dr->x = c->nodeX[k];
        dr->designHeight = ancf_cat_design_height(c, dr->x);
        dr->sContact = ancfWireNodeS(m, c->cw, k);
        dr->sMessenger = ancfWireNodeS(m, c->mw, k);
        double dx = w->qm[4 * k] - w->qc[4 * k], dz = w->qm[4 * k + 1] - w->qc[4 * k + 1];
        double len = sqrt(dx * dx + dz * dz);
        if (!(dz > 0.0)) {
            ancf_set_error(
                err, errSize,
                "dropper %d (span %d, x = %.3f m): the messenger sags to "
                "%.4f m below the contact wire, no free length > 0 exists (encumbrance %g m "
                "too small for the messenger's sag)",
                i, dr->span, dr->x, -dz, d->encumbrance);
            return ANCF_EINVAL;
        }
        if (w->Fd[i] < 0.0 && d->dropperLaw == ANCF_SPRING_TENSION_ONLY) {
            ancf_set_error(err, errSize,
                           "dropper %d (span %d, x = %.3f m) would have to push with "
                           "%.3g N to hold the contact wire at its design height: check presag and "
                           "dropperX, or use dropperLaw = ANCF_SPRING_LINEAR",
                           i, dr->span, dr->x, -w->Fd[i]);
            return ANCF_EINVAL;
        }
        dr->freeLength = len - w->Fd[i] / d->dropperStiffness;
        if (!(dr->freeLength > 0.0)) {
            ancf_set_error(
                err, errSize,
                "dropper %d (span %d, x = %.3f m) would need the free length "
                "%.4g m <= 0: the messenger sags below the contact wire (encumbrance %g m too "
                "small for the sag)",
                i, dr->span, dr->x, dr->freeLength, d->encumbrance);
            return ANCF_EINVAL;
        }
        ancfSpringDef sd = ancfDefaultSpringDef();
        sd.a.wire = c->mw;
        sd.a.s = dr->sMessenger;
        sd.b.wire = c->cw;
        sd.b.s = dr->sContact;
        sd.k = d->dropperStiffness;
        sd.c = d->dropperDamping;
        sd.freeLength = dr->freeLength;
        sd.mass = d->dropperMass;
        sd.law = d->dropperLaw;
        if ((s = ancfMeshAddSpring(m, &sd, &dr->spring, err, errSize)) != ANCF_OK) return s;
        if ((s = addMass(m, c->cw, k, d->contactClampMass, err, errSize)) != ANCF_OK) return s;
        if ((s = addMass(m, c->mw, k, d->messengerClampMass, err, errSize)) != ANCF_OK) return s;
    }
    if ((s = ancfMeshFinalize(m, err, errSize)) != ANCF_OK) return s;

    /* the stress-free element lengths of the stages, on the new reference lengths */
    for (int j = 0; j + 1 < n; j++) {
        double lc = c->cwS[j + 1] - c->cwS[j];
        double lm = ancfWireNodeS(m, c->mw, j + 1) - ancfWireNodeS(m, c->mw, j);
        if ((s = ancfMeshSetElementLambda0(m, c->cw, j, w->Lfc[j] / lc, err, errSize)) != ANCF_OK)
            return s;
        if ((s = ancfMeshSetElementLambda0(m, c->mw, j, w->Lfm[j] / lm, err, errSize)) != ANCF_OK)
            return s;
    }
    return ANCF_OK;
}

/* Distances from node k to the neighbouring held node on each side [m]. */
static void heldNeighbours(const ancfCatenary *c, const Work *w, int k, double *d1, double *d2) {
    int a = k - 1, b = k + 1;
    while (a > 0 && !w->held[a])
        a--;
    while (b < w->n - 1 && !w->held[b])
        b++;
    *d1 = c->nodeX[k] - c->nodeX[a < 0 ? 0 : a];
    *d2 = c->nodeX[b > w->n - 1 ? w->n - 1 : b] - c->nodeX[k];
}

static ancfStatus stage3(ancfCatenary *c, Work *w, int *iters, char *err, size_t errSize) {
    const ancfCatenaryDef *d = &c->def;
    ancfStatus s = buildFull(c, w, err, errSize);
    double *errD = malloc(sizeof(double) * (c->nDroppers + 1));
    double *errS = malloc(sizeof(double) * (c->spans + 1));
    if (s == ANCF_OK && (!errD || !errS)) {
        ancf_set_error(err, errSize, "out of memory");
        s = ANCF_ENOMEM;
    }
    double residual = 0.0;
    if (s == ANCF_OK)
        s = solveStatic(c->mesh, NULL, 0, iters, &residual, &c->report.warnings, err, errSize);
    if (s == ANCF_OK) s = measure(c, errD, errS, err, errSize);
    c->report.iterations = 0;
    while (s == ANCF_OK && c->report.maxHeightError > d->formTolerance &&
           c->report.iterations < d->formMaxIterations) {
        /* a too-high contact wire point gets a longer dropper (gain 1 never overshoots: a
         * dropper's length change moves the contact wire by at most as much); a steady arm
         * loses preload by its error times a lower estimate of the local wire stiffness */
        for (int i = 0; i < c->nDroppers; i++) {
            c->droppers[i].freeLength += errD[i];
            if (!(c->droppers[i].freeLength > 0.0)) {
                ancf_set_error(err, errSize,
                               "dropper %d (x = %.3f m): the correction pass needs the free length "
                               "%.4g m <= 0",
                               i, c->droppers[i].x, c->droppers[i].freeLength);
                s = ANCF_EINVAL;
                break;
            }
            s = ancfMeshSetSpringFreeLength(c->mesh, c->droppers[i].spring,
                                            c->droppers[i].freeLength, err, errSize);
            if (s != ANCF_OK) break;
        }
        for (int i = 1; s == ANCF_OK && i < c->spans; i++) {
            double d1, d2;
            heldNeighbours(c, w, c->supportNode[i], &d1, &d2);
            double kEst =
                d->steadyArmStiffness + 0.25 * d->contactWire.tension * (1.0 / d1 + 1.0 / d2);
            c->steadyArmPreload[i] -= kEst * errS[i];
            s = ancfMeshSetGroundSpringPreload(c->mesh, c->steadyArm[i], 0.0,
                                               c->steadyArmPreload[i], err, errSize);
        }
        if (s == ANCF_OK)
            s = solveStatic(c->mesh, NULL, 0, iters, &residual, &c->report.warnings, err, errSize);
        if (s == ANCF_OK) s = measure(c, errD, errS, err, errSize);
        c->report.iterations++;
    }
    if (s != ANCF_OK) prefixErr(err, errSize, "stage 3 (full model)");
    c->report.residual = residual;
    free(errD);
    free(errS);
    return s;
}

ancfStatus ancf_cat_form_find(ancfCatenary *c, char *err, size_t errSize) {
    int n = c->nodes, nd = c->nDroppers, spans = c->spans;
    Work w;
    memset(&w, 0, sizeof w);
    w.n = n;
    w.x = malloc(sizeof(double) * n);
    w.z = malloc(sizeof(double) * n);
    w.tx = malloc(sizeof(double) * n);
    w.tz = malloc(sizeof(double) * n);
    w.lam = malloc(sizeof(double) * n);
    w.qc = malloc(sizeof(double) * 4 * n);
    w.qm = malloc(sizeof(double) * 4 * n);
    w.Lfc = malloc(sizeof(double) * n);
    w.Lfm = malloc(sizeof(double) * n);
    w.Fd = calloc(nd + 1, sizeof(double));
    w.Rs = calloc(spans + 1, sizeof(double));
    w.Rm = calloc(spans + 1, sizeof(double));
    w.P = calloc(n, sizeof(double));
    w.held = calloc(n, sizeof(int));
    c->cwS = malloc(sizeof(double) * n);
    if (!w.x || !w.z || !w.tx || !w.tz || !w.lam || !w.qc || !w.qm || !w.Lfc || !w.Lfm || !w.Fd ||
        !w.Rs || !w.Rm || !w.P || !w.held || !c->cwS) {
        freeWork(&w);
        ancf_set_error(err, errSize, "form finding: out of memory (%d nodes per wire)", n);
        return ANCF_ENOMEM;
    }
    w.held[0] = w.held[n - 1] = 1;
    for (int i = 0; i <= spans; i++)
        w.held[c->supportNode[i]] = 1;
    for (int i = 0; i < nd; i++)
        w.held[c->dropperNode[i]] = 1;

    int iters = 0;
    c->report.warnings = 0u;
    ancfStatus s = stage1(c, &w, &iters, err, errSize);
    if (s == ANCF_OK) s = stage2(c, &w, &iters, err, errSize);
    if (s == ANCF_OK) s = stage3(c, &w, &iters, err, errSize);
    c->report.staticIterations = iters;
    c->report.converged = c->report.maxHeightError <= c->def.formTolerance;
    c->report.maxSteadyArmPreload = 0.0;
    for (int i = 1; i < spans; i++)
        if (c->steadyArmPreload[i] > c->report.maxSteadyArmPreload)
            c->report.maxSteadyArmPreload = c->steadyArmPreload[i];
    if (s == ANCF_OK) {
        c->nq = 4 * ancfMeshNodeCount(c->mesh);
        c->qStatic = malloc(sizeof(double) * c->nq);
        c->vZero = calloc(c->nq, sizeof(double));
        if (!c->qStatic || !c->vZero) {
            ancf_set_error(err, errSize, "form finding: out of memory");
            s = ANCF_ENOMEM;
        } else {
            ancfMeshGetState(c->mesh, c->qStatic, NULL);
        }
    }
    freeWork(&w);
    return s;
}

/* --- static elasticity ----------------------------------------------------------------- */

ancfStatus ancfCatenaryElasticity(ancfCatenary *c, double x, double force, double *elasticity,
                                  char *err, size_t errSize) {
    if (!c || !elasticity) {
        ancf_set_error(err, errSize, "ancfCatenaryElasticity: NULL argument");
        return ANCF_EINVAL;
    }
    ancfStatus s =
        ancf_check_range("ancfCatenaryElasticity", "force", force, 0, 1, INFINITY, 1, err, errSize);
    if (s != ANCF_OK) return s;
    s = ancfCatenaryRestoreStatic(c, err, errSize);
    if (s != ANCF_OK) return s;
    ancfPointLoad load;
    load.p.wire = c->cw;
    if ((s = ancfWireLocateX(c->mesh, c->cw, x, &load.p.s, NULL, 0)) != ANCF_OK) {
        ancf_set_error(err, errSize,
                       "ancfCatenaryElasticity: x = %g m is not on the contact wire [0, %g] m", x,
                       ancfCatenaryLength(c));
        return s;
    }
    load.fx = 0.0;
    load.fz = force;
    double r0[2], r1[2];
    ancfWireEval(c->mesh, load.p, r0, NULL, NULL, NULL, 0);
    s = solveStatic(c->mesh, &load, 1, NULL, NULL, NULL, err, errSize);
    if (s == ANCF_OK) {
        ancfWireEval(c->mesh, load.p, r1, NULL, NULL, NULL, 0);
        *elasticity = (r1[1] - r0[1]) / force;
    } else {
        prefixErr(err, errSize, "static elasticity");
    }
    ancfStatus s2 = ancfCatenaryRestoreStatic(c, s == ANCF_OK ? err : NULL, errSize);
    return s != ANCF_OK ? s : s2;
}
