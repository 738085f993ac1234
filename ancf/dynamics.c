/* dynamics.c - implicit time integration of the mesh: generalised-alpha.
 *
 * Chung & Hulbert (1993, J. Appl. Mech. 60, eqs. 2-4 and 25) with the force average of
 * Erlicher et al. (2002) for nonlinear forces:
 *     M [(1-am) a1 + am a0] = (1-af) f(q1, v1) + af f(q0, v0) + P
 *     q1 = q0 + h v0 + h^2 [(1/2 - beta) a0 + beta a1],  v1 = v0 + h [(1-gamma) a0 + gamma a1]
 *     am = (2 rho - 1)/(rho + 1), af = rho/(rho + 1), gamma = 1/2 - am + af,
 *     beta = (1 - am + af)^2 / 4,  rho = rhoInf.
 * f = external - internal (gravity, point forces, elastic, Rayleigh and discrete damping,
 * springs); P = the step's point loads, held over the step.  rhoInf = 1 gives am = af = 1/2,
 * gamma = 1/2, beta = 1/4: the trapezoidal rule.
 *
 * Newton on q1 with the effective matrix
 *     J = (1-am)/(beta h^2) M + (1-af) [K_t + gamma/(beta h) C],
 * C = sum(alpha_e M_e + beta_e K_t,e) + dampers.  The Rayleigh force beta K_t(q) v is exact
 * (a directional derivative at the current q); J leaves out its derivative with respect to q
 * (the K_t in the damping term is frozen within an iteration), which only slows Newton
 * slightly.  CHOLMOD: the symbolic analysis of the mesh is copied, never redone; numeric
 * factorisations follow ancfRefactor.  All work arrays are sized here: a step allocates
 * nothing.
 *
 * Convergence.  A step is converged when the residual is below max(tolResidual, roundoff
 * floor), or the last correction below tolStep, or the scaled test below holds.  On the
 * EN 50318 line the largest residual sits in x at the load point.  With a factor reused across
 * steps the
 * correction after the second iteration is ~1e-6 m and the residual ~1e-2 N; the scaled test
 * accepts there.  Accepting after the first correction is not possible without another
 * force evaluation: the next step needs f(q1) of the accepted state (the af f0 term).
 * The predictor is a1 = a0; the Newmark predictor (a1 = 0) and a linear extrapolation of
 * a gave the same iterations on EN 50318 (4.26-4.29/step with the tight test).
 *
 * The scaled test (ancfDynamicsDef.tolDisplacement, tolLoadFraction): a step is also
 * converged when the last Newton correction |dq|_inf < tolDisplacement [m] AND
 * |residual|_inf < tolLoadFraction times the step's load scale [N] (the largest nodal load:
 * step loads, point forces, half the weight of an element, weight of a point mass).  The
 * absolute residual test is ruled by the stiff axial direction (EA/l ~ 3.5e7 N/m on the
 * EN 50318 line, where 0.1 N is 3e-9 m) and by the roundoff floor (~2e-5 N for the 600 m
 * line).  tolDisplacement = 0 switches the test off (so does a zero load scale: no gravity
 * and no loads).  Defaults tolDisplacement = 2e-6 m, tolLoadFraction = 1e-3 (0.12 N for the
 * 120 N EN 50318 load), from a convergence study: 8640 steps of EN 50318 at 250 km/h against
 * the tight test, the contact wire's height under the load and at the supports, and every
 * node's position, agree to 1e-6 m (8e-7 m measured; the step h = 1 ms itself differs from
 * h = 0.5 ms by 6e-5 m); 2.5 instead of 4.3 Newton iterations per step.  tolDisplacement =
 * 1e-5 m gives 2.0 iterations per step and 1.4e-6 m.
 *
 * Warnings (ancf.h).  ANCF_WARN_NEWTON_SLOW: more corrections than slowIterations in one
 * step; the moving-load runs of the tests need at most 4 with the default 4 (the WHEN_SLOW
 * renewal keeps a step there), so a step beyond it met something the predictor and the
 * factor did not foresee.  ANCF_WARN_NEWTON_STAGNATED: accepted on tolStep alone, i.e. the
 * correction vanished while the residual stayed above max(tolResidual, floor) and the
 * scaled test: the accepted state is not balanced to the asked tolerance.  Measured on the
 * 60 m span of test_warnings.c under 100 N: with the scaled test off (tolDisplacement = 0)
 * and the factor kept across steps (WHEN_SLOW), 2 of 20 steps end that way (the stale factor
 * cannot take the residual down to the roundoff floor); with the defaults, none.
 *
 * The fast scheme (ANCF_SCHEME_MODIFIED_NEWTON; issue 9).  The same equations, solved with
 * less work per step:
 * - No force evaluation at the accepted state.  The next step needs f(q0, v0) only in the
 *   alpha_f blend; it takes the force the balance implies instead,
 *       (1-af) f1 = (1-am) M a1 - b0 - P,   b0 = af f0 - am M a0,
 *   stored as z = -(b0 + P)/(1-af) so that f0 = (1-am)/(1-af) M a0 + z, and M a0 comes free
 *   with the next step's first force pass (the predictor a1 = a0).  Its error is the
 *   residual left at acceptance, carried with the factor -af/(1-af) = -rhoInf per step (it
 *   does not grow).  A step accepted on the residual tests (evaluated each iteration as in
 *   the reference) keeps its exact force instead.
 * - Accepted right after a correction below tolCorrection (a modified-Newton step with the
 *   factor kept across steps, WHEN_SLOW).  The factor is also renewed when a spring changed
 *   between slack and taut since it was made: near the load the droppers go slack, and a
 *   factor that still holds a slack dropper's 1e5 N/m made the second and third corrections
 *   of a step nearly equal (2.5e-6 then 2.2e-6 m, a contraction of ~0.7 instead of ~1e-2).
 * - Force pass: elements eight at a time in vectorised loops (element_batch.c: AVX-512F,
 *   AVX2 and baseline copies, the same bits), per-element outputs summed per node in a
 *   fixed order (ancf_force_split); M a1 in the same pass.  ancfDynamicsDef.threads shares
 *   its element and node phases (OpenMP, a fixed partition: the same bits on any count).
 * - Factor and solves (both schemes): the catenary's free coordinates are numbered in
 *   reverse Cuthill-McKee order (pattern.c: half-bandwidth 15 on EN 50318), the effective
 *   matrix is factored as a dense band and solved in blocks of 4 rows with the block's
 *   triangle inverted (band.c): 53 us per solve instead of 124 us with CHOLMOD's sweeps; a
 *   factorisation with its blocks 0.85 ms instead of 1.07 ms for cholmod_factorize alone, and
 *   the assembly's element tangents in vectorised batches (0.44 ms instead of 0.72-1.25 ms).
 * Two threads, measured (bench_catenary --threads 2, 2000 steps, this 2-core machine shared
 * with other jobs): see the table below; with OpenMP's default wait policy a worker that
 * sleeps between passes waits for a core each time on a loaded machine (median 24 ms per
 * step in one run); OMP_WAIT_POLICY=active keeps it spinning.
 * Tried and removed: a linear extrapolation of the acceleration as the fast scheme's
 * predictor (a1 = 2 a0 - a_prev): 2.08 corrections per step instead of 2.00 and 1.36e-6 m
 * instead of 0.96e-6 m (2000 steps): the first correction is ruled by the moving load, not
 * by the smoothness of a.  The factor's blocks stored in float (half the bytes): 75-84 us
 * per solve while CHOLMOD's sweeps took 185-208 us in the same runs (double: 53-59 us against
 * 123-168 us), no gain to measure (the sweeps are bound by their chain, not by memory), and a
 * less exact Newton matrix; removed.  Blocks of 8 rows (one AVX-512 register, half
 * the chain steps): 86-90 us per solve instead of 53 us.  Reciprocals 1/l, 1/lambda0 once per
 * element instead of once per Gauss point in the batch: no change (245 ns per batch either way).
 * Earlier (with CHOLMOD's factor): a linearly implicit step (one correction per step,
 * tolCorrection 1e-2): 4.6e-3 m from the tight reference.  A low-rank (Woodbury) correction
 * of the kept factor for the switched droppers instead of a refactorisation (2 solves per
 * switched dropper, the factor from t = 0 kept all run: 0.007 factorisations per step): the
 * same speed within 3 % (mean speed-up 2.31 vs 2.26, median 2.15 vs 2.25 in alternating
 * runs), and 2.30e-6 m under the load at the end of the line unless a contraction test
 * (ratio of corrections below 0.01) was added, then 1.58e-6 m: no gain, more code; removed.
 * A forward sweep by rows (a gather with four partial sums, L copied by rows at each
 * factorisation): 125 us per solve instead of 130 us; sweeps over the contiguous runs of L's
 * columns without index loads: 190 us, slower; neither kept (the band solve replaced both).
 * Measured, EN 50318, 8640 steps, against the tight reference (bench_catenary
 * --tol-displacement 0), largest |dz| of the contact wire under the load / at any support
 * (with CHOLMOD's factor; the band code of issue 9 moves every coordinate by < 3e-11 m):
 *     tolCorrection                          corr./step  fact./step  |dz| (um)
 *     1e-5, no renewal on switches           2.00        0.000       2.47 / 1.44
 *     1e-5 (default)                         2.00        0.064       1.35 / 0.95
 *     3e-6                                   2.25        0.114       0.71 / 0.62
 *     1e-2 (one correction), no renewal      1.02        0.000       4571 / 4375
 * Time per step, bench_catenary --tol-displacement 0 (8640 steps, both schemes in one run,
 * this 2-core machine shared with other jobs and loaded: the reference's median was 2.9-3.1 ms
 * here against 1.5 ms when the table above was made), the code before issue 9's band code,
 * AVX-512 batches and vector loops, and after, in consecutive runs:
 *                           median   99.9 %   worst    mean     real-time  speed-up (med/mean)
 *     fast, before          0.817    5.79     10.8     0.983    1.02       3.75 / 4.03
 *     fast, 1 thread        0.493    6.85     15.9     0.691    1.45       5.80 / 5.30
 *     fast, 2 threads (*)   0.387    28.3     36.1     1.888    0.53       6.87 / 2.00
 * (ms; * OMP_WAIT_POLICY=active: the second thread shortens the median step, but on this
 * loaded machine it is descheduled often enough to double the mean).  The fast scheme alone,
 * 2000 steps, alternating runs: 0.78-0.97 ms before, 0.557-0.570 ms after (mean; real-time
 * 1.76-1.80).  Largest |dz| fast - tight reference: 1.353e-6 m under the load, 0.951e-6 m at
 * the supports, before and after alike.  A step with a factorisation: 2.16 ms (median)
 * instead of 3.36 ms.  Where the fast step goes now (perf, 2000 steps): the band sweeps
 * ~20 %, the element batch ~16 %, the rest of the force pass (gathers, node sums) ~15 %, the
 * step's vector loops ~12 %, the factorisations ~8 % (0.064 per step, ~0.9 ms each). */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_internal.h"

struct ancfDynamics {
    ancfMesh *m;
    ancfDynamicsDef def;
    double am, af, gamma, beta, t;
    double *q0, *v0, *a0, *f0; /* state at the start of the step (full 4N) */
    double *q1, *v1, *a1, *f1; /* iterate */
    double *P;                 /* step loads through S^T (full) */
    double *cm, *mc;           /* (1-am) a1 + am a0 and M times it (full) */
    double *r, *tmp;           /* free-size work */
    double *Ax;                /* effective matrix values */
    cholmod_factor *L;
    /* A failed step keeps the factor it started with: the first renewal of a step factors
     * into Lspare and swaps it in; a failure swaps back (both numeric, made at create time,
     * so a step allocates nothing).  haveFactor0 and tautAtStart hold the rest. */
    cholmod_factor *Lspare;
    ancfBand band, bandSpare; /* banded copies of L and Lspare (m->bandKD > 0; band.c) */
    int haveFactor, haveFactor0, renewedInStep;
    double tolRes;  /* max(tolResidual, roundoff floor) [N] */
    double wScale;  /* largest nodal weight (elements, point masses) [N] ... */
    double wScaleG; /* ... for this gravity [m/s^2] (recomputed when the mesh's changes) */
    long steps, iterations, factorizations;
    long warnings[ANCF_WARN_COUNT]; /* accepted steps that raised each warning */
    /* ANCF_SCHEME_MODIFIED_NEWTON */
    ancfSplitWork split;
    double *ma, *b0, *z; /* M a1, the step's constant af f0 - am M a0, implied-force offset */
    int exactF0;         /* 1: f0 holds f(q0, v0); 0: f0 = (1-am)/(1-af) M a0 + z */
    unsigned char *tautAtFactor; /* per spring: taut when the factor was made */
    unsigned char *tautAtStart;  /* ... at the start of the step */
};

ancfDynamicsDef ancfDefaultDynamicsDef(void) {
    ancfDynamicsDef d;
    memset(&d, 0, sizeof d);
    d.h = 1e-3;     /* 1 ms macro step (architecture, ancf.md: 0.1-1 ms in the literature) */
    d.rhoInf = 0.9; /* mild numerical damping (ancf.md: 0.6-0.9 typical) */
    d.maxIterations = 20;
    d.tolResidual = 1e-6;
    d.tolStep = 1e-10;
    d.refactor = ANCF_REFACTOR_WHEN_SLOW;
    d.slowIterations = 4;
    /* convergence study on EN 50318 (ancfDynamicsDef): the contact wire's height under the
     * load and at the supports agrees with the tight test to 1e-6 m over the 600 m run */
    d.tolDisplacement = 2e-6;
    d.tolLoadFraction = 1e-3;
    d.scheme = ANCF_SCHEME_NEWTON;
    d.tolCorrection = 1e-5;
    d.threads = 1;
    d.cookie = ANCF_DEF_COOKIE;
    return d;
}

void ancfDynamicsDestroy(ancfDynamics *d) {
    if (!d) return;
    if (d->L) cholmod_free_factor(&d->L, &d->m->cc);
    if (d->Lspare) cholmod_free_factor(&d->Lspare, &d->m->cc);
    ancf_band_free(&d->band);
    ancf_band_free(&d->bandSpare);
    free(d->q0);
    free(d->v0);
    free(d->a0);
    free(d->f0);
    free(d->q1);
    free(d->v1);
    free(d->a1);
    free(d->f1);
    free(d->P);
    free(d->cm);
    free(d->mc);
    free(d->r);
    free(d->tmp);
    free(d->Ax);
    free(d->ma);
    free(d->b0);
    free(d->z);
    free(d->tautAtFactor);
    free(d->tautAtStart);
    ancf_split_free(&d->split);
    free(d);
}

/* Factors Ax into d->band on a band numbering (band.c), else into d->L (CHOLMOD). */
static ancfStatus factorInto(ancfDynamics *d, const double *Ax, const char *who, char *err,
                             size_t errSize) {
    if (d->m->bandKD > 0) return ancf_band_factor(d->m, Ax, &d->band, who, err, errSize);
    return ancf_factor(d->m, d->L, Ax, who, err, errSize);
}

/* x = J^-1 b with the current factor (x may alias b). */
static ancfStatus solveWith(ancfDynamics *d, const double *b, double *x, char *err,
                            size_t errSize) {
    if (d->m->bandKD > 0) {
        ancf_band_solve(&d->band, b, x);
        return ANCF_OK;
    }
    return ancf_solve(d->m, d->L, b, x, err, errSize);
}

/* Swaps the factor and its band copy with the spare ones. */
static void swapFactors(ancfDynamics *d) {
    cholmod_factor *sw = d->L;
    d->L = d->Lspare;
    d->Lspare = sw;
    ancfBand b = d->band;
    d->band = d->bandSpare;
    d->bandSpare = b;
}

/* Takes the mesh's state as the start state: f0 and the accelerations M a0 = f0 + P0, P0
 * the generalised start loads (full 4N) or NULL. */
static ancfStatus restart(ancfDynamics *d, const double *P0, char *err, size_t errSize) {
    ancfMesh *m = d->m;
    size_t nc = 4 * (size_t)m->nNodes;
    int n = m->nFree;
    memcpy(d->q0, m->q, nc * sizeof(double));
    memcpy(d->v0, m->v, nc * sizeof(double));
    for (size_t i = 0; i < nc; i++)
        if (m->dof[i] < 0) d->v0[i] = 0.0; /* fixed coordinates do not move */
    int bad = ancf_force(m, d->q0, d->v0, 1.0, NULL, 0, 1, d->f0, NULL, NULL);
    for (int i = 0; i < n; i++)
        d->r[i] = d->f0[m->coordOf[i]] + (P0 ? P0[m->coordOf[i]] : 0.0);
    int im = ancf_argmax_abs(d->r, n);
    if (bad >= 0 || !isfinite(d->r[im])) {
        char where[128];
        ancf_coord_name(m, m->coordOf[im], where, sizeof where);
        ancf_set_error(err, errSize,
                       "ancfDynamics: t = %g s: non-finite force in the start state at %s", d->t,
                       where);
        return ANCF_ENAN;
    }
    ancfStatus st = factorInto(d, m->Mx, "ancfDynamics (mass matrix)", err, errSize);
    if (st != ANCF_OK) return st;
    st = solveWith(d, d->r, d->tmp, err, errSize);
    if (st != ANCF_OK) return st;
    memset(d->a0, 0, nc * sizeof(double));
    for (int i = 0; i < n; i++)
        d->a0[m->coordOf[i]] = d->tmp[i];
    d->haveFactor = 0; /* L now holds M's factor */
    d->exactF0 = 1;
    return ANCF_OK;
}

/* The largest nodal weight (half an element, a point mass) under the mesh's gravity: the
 * load scale of the scaled convergence test when no larger load acts. */
static void updateWeightScale(ancfDynamics *d) {
    const ancfMesh *m = d->m;
    double g = fabs(m->g), w = 0.0;
    for (int e = 0; e < m->nElems; e++) {
        double we = 0.5 * m->elems[e].rhoA * m->elems[e].l * g;
        if (we > w) w = we;
    }
    for (int p = 0; p < m->nPm; p++)
        if (m->pm[p].m * g > w) w = m->pm[p].m * g;
    d->wScale = w;
    d->wScaleG = m->g;
}

/* Every field of a dynamics definition (the pointer checked by the caller). */
static ancfStatus checkDef(const ancfDynamicsDef *df, char *err, size_t errSize) {
    const char *fn = "ancfDynamicsCreate";
    const double inf = INFINITY;
    ancfStatus st;
    if ((st = ancf_check_range(fn, "ancfDynamicsDef.h", df->h, 0, 1, 1, 0, err, errSize)) !=
            ANCF_OK ||
        (st = ancf_check_range(fn, "ancfDynamicsDef.rhoInf", df->rhoInf, 0, 0, 1, 0, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfDynamicsDef.maxIterations", df->maxIterations, 1, 1000, err,
                             errSize)) != ANCF_OK ||
        (st = ancf_check_range(fn, "ancfDynamicsDef.tolResidual", df->tolResidual, 0, 1, inf, 1,
                               err, errSize)) != ANCF_OK ||
        (st = ancf_check_range(fn, "ancfDynamicsDef.tolStep", df->tolStep, 0, 1, inf, 1, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfDynamicsDef.refactor", (long)df->refactor,
                             ANCF_REFACTOR_EVERY_ITERATION, ANCF_REFACTOR_WHEN_SLOW, err,
                             errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfDynamicsDef.slowIterations", df->slowIterations, 1, 1000, err,
                             errSize)) != ANCF_OK ||
        (st = ancf_check_range(fn, "ancfDynamicsDef.tolDisplacement", df->tolDisplacement, 0, 0,
                               inf, 1, err, errSize)) != ANCF_OK ||
        (st = ancf_check_range(fn, "ancfDynamicsDef.tolLoadFraction", df->tolLoadFraction, 0, 1, 1,
                               0, err, errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfDynamicsDef.scheme", (long)df->scheme, ANCF_SCHEME_NEWTON,
                             ANCF_SCHEME_MODIFIED_NEWTON, err, errSize)) != ANCF_OK ||
        (st = ancf_check_range(fn, "ancfDynamicsDef.tolCorrection", df->tolCorrection, 0, 1, inf, 1,
                               err, errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfDynamicsDef.threads", df->threads, 1, ANCF_MAX_THREADS, err,
                             errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfDynamicsDef.startLoadCount", df->startLoadCount, 0, INT_MAX,
                             err, errSize)) != ANCF_OK)
        return st;
    if (df->startLoadCount > 0 && !df->startLoads) {
        ancf_set_error(err, errSize,
                       "%s: ancfDynamicsDef.startLoads is NULL with startLoadCount = %d", fn,
                       df->startLoadCount);
        return ANCF_EINVAL;
    }
    return ANCF_OK;
}

ancfStatus ancfDynamicsDefValidate(const ancfDynamicsDef *def, char *err, size_t errSize) {
    ancfStatus st = ANCF_CHECK_DEF(def, "ancfDynamicsDefValidate", "ancfDynamicsDef", err, errSize);
    if (st == ANCF_OK) st = checkDef(def, err, errSize);
    return st;
}

ancfStatus ancfDynamicsCreate(ancfMesh *m, const ancfDynamicsDef *def, ancfDynamics **out,
                              char *err, size_t errSize) {
    if (!out) {
        ancf_set_error(err, errSize, "ancfDynamicsCreate: out is NULL");
        return ANCF_EINVAL;
    }
    *out = NULL;
    ancfStatus st = ancf_check_ready(m, "ancfDynamicsCreate", err, errSize);
    if (st == ANCF_OK)
        st = ANCF_CHECK_DEF(def, "ancfDynamicsCreate", "ancfDynamicsDef", err, errSize);
    if (st == ANCF_OK) st = checkDef(def, err, errSize);
    if (st != ANCF_OK) return st;
    const ancfDynamicsDef df = *def;
    ancfDynamics *d = calloc(1, sizeof *d);
    if (!d) {
        ancf_set_error(err, errSize, "ancfDynamicsCreate: out of memory");
        return ANCF_ENOMEM;
    }
    d->m = m;
    d->def = df;
    d->def.startLoads = NULL; /* read at creation only */
    d->def.startLoadCount = 0;
    double rho = df.rhoInf;
    d->am = (2.0 * rho - 1.0) / (rho + 1.0);
    d->af = rho / (rho + 1.0);
    d->gamma = 0.5 - d->am + d->af;
    d->beta = 0.25 * (1.0 - d->am + d->af) * (1.0 - d->am + d->af);
    size_t nc = 4 * (size_t)m->nNodes, n = (size_t)m->nFree;
    size_t nnz = ((const int *)m->A->p)[m->nFree];
    double **full[] = {&d->q0, &d->v0, &d->a0, &d->f0, &d->q1, &d->v1,
                       &d->a1, &d->f1, &d->P,  &d->cm, &d->mc};
    for (size_t k = 0; k < sizeof full / sizeof full[0]; k++)
        *full[k] = calloc(nc, sizeof(double));
    d->r = calloc(n, sizeof(double));
    d->tmp = calloc(n, sizeof(double));
    d->Ax = calloc(nnz, sizeof(double));
    /* CHOLMOD's factors only without a band numbering (the band code has its own) */
    int band = m->bandKD > 0;
    if (!band) d->L = cholmod_copy_factor(m->L, &m->cc);
    int ok = d->r && d->tmp && d->Ax && (band || d->L) && ancf_band_init(m, &d->band) == ANCF_OK &&
             ancf_band_init(m, &d->bandSpare) == ANCF_OK;
    if (df.scheme == ANCF_SCHEME_MODIFIED_NEWTON) {
        d->ma = calloc(nc, sizeof(double));
        d->b0 = calloc(nc, sizeof(double));
        d->z = calloc(nc, sizeof(double));
        d->tautAtFactor = calloc(m->nSprings > 0 ? (size_t)m->nSprings : 1, 1);
        d->tautAtStart = calloc(m->nSprings > 0 ? (size_t)m->nSprings : 1, 1);
        ok = ok && d->tautAtFactor && d->tautAtStart && d->ma && d->b0 && d->z &&
             ancf_split_init(m, df.threads, &d->split) == ANCF_OK;
    }
    for (size_t k = 0; k < sizeof full / sizeof full[0]; k++)
        ok = ok && *full[k];
    if (!ok) {
        ancf_set_error(err, errSize, "ancfDynamicsCreate: out of memory");
        ancfDynamicsDestroy(d);
        return ANCF_ENOMEM;
    }
#if defined(_OPENMP)
    if (df.threads > 1) { /* the runtime makes its team now, not in the first step */
#pragma omp parallel num_threads(df.threads)
        {}
    }
#endif
    double floor = ancf_residual_floor(m);
    d->tolRes = df.tolResidual > floor ? df.tolResidual : floor;
    updateWeightScale(d);
    /* the start loads, resolved into d->P (free until the first step) */
    memset(d->P, 0, 4 * (size_t)m->nNodes * sizeof(double));
    for (int i = 0; i < df.startLoadCount; i++) {
        ancfMatPt mp;
        char what[96];
        snprintf(what, sizeof what, "ancfDynamicsDef.startLoads[%d]", i);
        st = ancf_resolve(m, df.startLoads[i].p, &mp, what, err, errSize);
        if (st == ANCF_OK)
            st = ancf_check_range(what, "fx", df.startLoads[i].fx, -INFINITY, 1, INFINITY, 1, err,
                                  errSize);
        if (st == ANCF_OK)
            st = ancf_check_range(what, "fz", df.startLoads[i].fz, -INFINITY, 1, INFINITY, 1, err,
                                  errSize);
        if (st != ANCF_OK) {
            ancfDynamicsDestroy(d);
            return st;
        }
        ancf_point_add(m, &mp, df.startLoads[i].fx, df.startLoads[i].fz, d->P);
    }
    if ((st = restart(d, d->P, err, errSize)) != ANCF_OK) {
        ancfDynamicsDestroy(d);
        return st;
    }
    if (!band) d->Lspare = cholmod_copy_factor(d->L, &m->cc); /* numeric: no allocation later */
    if (!band && !d->Lspare) {
        ancf_set_error(err, errSize, "ancfDynamicsCreate: out of memory");
        ancfDynamicsDestroy(d);
        return ANCF_ENOMEM;
    }
    *out = d;
    return ANCF_OK;
}

double ancfDynamicsTime(const ancfDynamics *d) { return d ? d->t : 0.0; }

void ancfDynamicsCounters(const ancfDynamics *d, long *steps, long *iterations,
                          long *factorizations) {
    if (steps) *steps = d ? d->steps : 0;
    if (iterations) *iterations = d ? d->iterations : 0;
    if (factorizations) *factorizations = d ? d->factorizations : 0;
}

long ancfDynamicsWarningCount(const ancfDynamics *d, ancfWarning w) {
    if (!d || (int)w < 0 || w >= ANCF_WARN_COUNT) return -1;
    return d->warnings[w];
}

/* Residual of the balance on the free coordinates into d->r; returns |r|_inf, and the
 * element with a non-finite force or -1 in *bad. */
static double residual(ancfDynamics *d, int *bad, int *where) {
    ancfMesh *m = d->m;
    int n = m->nFree;
    size_t nc = 4 * (size_t)m->nNodes;
    double am = d->am, af = d->af;
    double *restrict cm = d->cm, *restrict r = d->r;
    const double *restrict a1 = d->a1, *restrict a0 = d->a0;
    for (size_t i = 0; i < nc; i++)
        cm[i] = (1.0 - am) * a1[i] + am * a0[i];
    *bad = ancf_force(m, d->q1, d->v1, 1.0, NULL, 0, 1, d->f1, d->cm, d->mc);
    const int *restrict co = m->coordOf;
    const double *restrict mc = d->mc, *restrict f1 = d->f1, *restrict f0 = d->f0,
                           *restrict P = d->P;
    for (int i = 0; i < n; i++) {
        int c = co[i];
        r[i] = mc[c] - ((1.0 - af) * f1[c] + af * f0[c] + P[c]);
    }
    *where = ancf_argmax_abs(d->r, n);
    return fabs(d->r[*where]);
}

/* The failures of an iteration, in the words of both schemes: a non-finite force or state
 * (element bad, free coordinate where), and no convergence in maxIterations corrections. */
static ancfStatus nonFinite(const ancfMesh *m, double t1, int bad, int where, int it, char *err,
                            size_t errSize) {
    char w[128];
    ancf_coord_name(m, m->coordOf[where], w, sizeof w);
    ancf_set_error(err, errSize,
                   "ancfDynamicsStep: t = %.6f s: non-finite force or state (element %d, %s) at "
                   "iteration %d",
                   t1, bad, w, it);
    return ANCF_ENAN;
}

static ancfStatus noConvergence(const ancfMesh *m, double t1, const char *scheme, int maxIterations,
                                double res, int where, double step, char *err, size_t errSize) {
    char w[128];
    ancf_coord_name(m, m->coordOf[where], w, sizeof w);
    ancf_set_error(err, errSize,
                   "ancfDynamicsStep: t = %.6f s: %s did not converge in %d iterations: residual "
                   "%.3g N at %s, last step %.3g m",
                   t1, scheme, maxIterations, res, w, step);
    return ANCF_ENOCONV;
}

/* One progress line per Newton iteration to the mesh's log sink, when there is one. */
static void logIteration(const ancfMesh *m, double t1, int it, double res, double step) {
    if (!m->log) return;
    char line[128];
    snprintf(line, sizeof line, "dynamics: t = %.6f s iteration %d: residual %.3e N, step %.3e m",
             t1, it, res, step);
    m->log(m->logUser, line);
}

/* Assembles and factors the Newton matrix cM M + cK K_t + cC C at the current iterate; the
 * step's first renewal goes into the spare factor (stepBegin, stepFailed).  On failure the
 * message names the time t1 and the factor is marked stale. */
static ancfStatus renewFactor(ancfDynamics *d, double t1, double cM, double cK, double cC,
                              char *err, size_t errSize) {
    ancfMesh *m = d->m;
    if (!d->renewedInStep) {
        swapFactors(d);
        d->renewedInStep = 1;
    }
    ancf_assemble(m, d->q1, d->v1, cM, cK, cC, d->Ax);
    char who[64];
    snprintf(who, sizeof who, "ancfDynamicsStep: t = %.6f s", t1);
    ancfStatus st = factorInto(d, d->Ax, who, err, errSize);
    d->haveFactor = st == ANCF_OK;
    return st;
}

/* What a failed step must give back besides the state: the factor it started with, whether
 * that was current, and the dropper states it was made for. */
static void stepBegin(ancfDynamics *d) {
    d->haveFactor0 = d->haveFactor;
    d->renewedInStep = 0;
    if (d->tautAtStart) memcpy(d->tautAtStart, d->tautAtFactor, (size_t)d->m->nSprings);
}

static void stepFailed(ancfDynamics *d) {
    if (d->renewedInStep) swapFactors(d);
    d->haveFactor = d->haveFactor0;
    if (d->tautAtStart) memcpy(d->tautAtFactor, d->tautAtStart, (size_t)d->m->nSprings);
}

/* The Newton correction dq = -dx (n free coordinates; dof: the free index of each of the nc
 * coordinates, or -1) applied to q1, and through the Newmark relations to a1 (ca = 1/(beta
 * h^2)) and v1 (cv = gamma/(beta h)); returns max |dq|, NaN when any dq is NaN (so that no
 * test accepts it).  The maximum in four partial maxima (independent chains; max is exact, so
 * the result does not depend on their order); the update over all coordinates in order, with
 * dq = -0.0 on the fixed ones (x + -0.0 is x for every x, so they keep their bits): three
 * contiguous streams instead of three scatters through coordOf, which cost ~10 cycles per
 * entry.  Restrict pointers in locals: through d-> the compiler would reload them after every
 * store. */
static double applyCorrection(int n, size_t nc, const int *restrict dof, const double *restrict dx,
                              double *restrict q1, double *restrict a1, double *restrict v1,
                              double ca, double cv) {
    double s[4] = {0.0, 0.0, 0.0, 0.0};
    int nan = 0, i = 0;
    for (; i + 3 < n; i += 4)
        for (int k = 0; k < 4; k++) {
            double a = fabs(dx[i + k]);
            nan |= a != a;
            s[k] = a > s[k] ? a : s[k];
        }
    for (; i < n; i++) {
        double a = fabs(dx[i]);
        nan |= a != a;
        s[0] = a > s[0] ? a : s[0];
    }
    for (size_t c = 0; c < nc; c++) {
        int f = dof[c];
        double dq = f >= 0 ? -dx[f] : -0.0;
        q1[c] += dq;
        a1[c] += ca * dq;
        v1[c] += cv * dq;
    }
    double m = s[0] > s[1] ? s[0] : s[1], m2 = s[2] > s[3] ? s[2] : s[3];
    return nan ? NAN : (m > m2 ? m : m2);
}

/* The fast scheme's iterations (ANCF_SCHEME_MODIFIED_NEWTON, see the top of the file): on
 * success *exact says whether f1 holds the force of the accepted state (accepted on the
 * residual) or not (accepted on the correction: the caller keeps the implied force). */
static ancfStatus iterateFast(ancfDynamics *d, double t1, double tolScaled, double cM, double cK,
                              double cC, ancfStepReport *rp, int *exact, char *err,
                              size_t errSize) {
    ancfMesh *m = d->m;
    const ancfDynamicsDef *df = &d->def;
    size_t nc = 4 * (size_t)m->nNodes;
    int n = m->nFree;
    double h = df->h, am = d->am, af = d->af, cf = (1.0 - am) / (1.0 - af);
    double res = INFINITY, prev = INFINITY, step = INFINITY;
    int sinceFactor = 0;
    const int *restrict co = m->coordOf;
    double *restrict q1 = d->q1, *restrict a1 = d->a1, *restrict v1 = d->v1, *restrict r = d->r;
    double *restrict ma = d->ma, *restrict b0 = d->b0, *restrict f1 = d->f1;
    double *restrict rf = d->cm; /* the reference scheme's work array, free here */
    const double *restrict P = d->P, *restrict z = d->z, *restrict f0 = d->f0;
    *exact = 0;
    for (int it = 0;; it++) {
        prev = res;
        int bad = ancf_force_split(m, &d->split, q1, v1, a1, f1, ma);
        if (it == 0) /* a1 = a0 here (predictor): ma is M a0 */
            for (size_t c = 0; c < nc; c++) {
                double f0c = d->exactF0 ? f0[c] : cf * ma[c] + z[c];
                b0[c] = af * f0c - am * ma[c];
            }
        /* over all coordinates (contiguous, vectorised), then one gather of the free ones:
         * four gathers per entry cost twice as much */
        for (size_t c = 0; c < nc; c++)
            rf[c] = (1.0 - am) * ma[c] - ((1.0 - af) * f1[c] + b0[c] + P[c]);
        for (int i = 0; i < n; i++)
            r[i] = rf[co[i]];
        int where = ancf_argmax_abs(r, n);
        res = fabs(r[where]);
        rp->residual = res;
        if (bad >= 0 || !isfinite(res)) return nonFinite(m, t1, bad, where, it, err, errSize);
        logIteration(m, t1, it, res, step);
        if (res < d->tolRes || (step < df->tolDisplacement && res < tolScaled)) {
            *exact = 1;
            return ANCF_OK;
        }
        if (it >= df->maxIterations)
            return noConvergence(m, t1, "modified Newton", df->maxIterations, res, where, step, err,
                                 errSize);
        /* WHEN_SLOW also renews the factor when a spring (a dropper) went slack or taut since
         * it was made: the stale factor keeps (or lacks) the dropper's 1e5 N/m, and the
         * corrections then contract by only ~0.7 near the load (dynamics.c, top) */
        int switched = 0;
        for (int i = 0; i < m->nSprings && !switched; i++)
            switched = d->split.taut[i] != d->tautAtFactor[i];
        int refactor = !d->haveFactor || df->refactor == ANCF_REFACTOR_EVERY_ITERATION ||
                       (df->refactor == ANCF_REFACTOR_EVERY_STEP && it == 0) ||
                       (df->refactor == ANCF_REFACTOR_WHEN_SLOW &&
                        (switched || sinceFactor >= df->slowIterations || (it > 1 && res > prev)));
        if (refactor) {
            memcpy(d->tautAtFactor, d->split.taut, (size_t)m->nSprings);
            ancfStatus st = renewFactor(d, t1, cM, cK, cC, err, errSize);
            if (st != ANCF_OK) return st;
            sinceFactor = 0;
            rp->factorizations++;
        }
        ancfStatus st = solveWith(d, r, d->tmp, err, errSize);
        if (st != ANCF_OK) return st;
        step = applyCorrection(n, nc, m->dof, d->tmp, q1, a1, v1, 1.0 / (d->beta * h * h),
                               d->gamma / (d->beta * h));
        sinceFactor++;
        rp->iterations++;
        if (step < df->tolCorrection) return ANCF_OK; /* accepted without a force evaluation */
    }
}

ancfStatus ancfDynamicsStep(ancfDynamics *d, const ancfPointLoad *loads, int loadCount,
                            ancfStepReport *rep, char *err, size_t errSize) {
    if (!d) {
        ancf_set_error(err, errSize, "ancfDynamicsStep: dynamics is NULL");
        return ANCF_EINVAL;
    }
    ancfMesh *m = d->m;
    const ancfDynamicsDef *df = &d->def;
    size_t nc = 4 * (size_t)m->nNodes;
    int n = m->nFree;
    double h = df->h, t1 = d->t + h;
    ancfStepReport rp = {0, 0, 0.0, d->tolRes, 0u};
    if (rep) *rep = rp;
    if (loadCount < 0 || (loadCount > 0 && !loads)) {
        ancf_set_error(err, errSize, "ancfDynamicsStep: t = %g s: loadCount = %d with loads %s", t1,
                       loadCount, loads ? "given" : "NULL");
        return ANCF_EINVAL;
    }
    /* the user may have moved the state since the last step (ancfMeshSetState): restart */
    if (memcmp(d->q0, m->q, nc * sizeof(double)) != 0 ||
        memcmp(d->v0, m->v, nc * sizeof(double)) != 0) {
        ancfStatus st = restart(d, NULL, err, errSize);
        if (st != ANCF_OK) return st;
    }
    memset(d->P, 0, nc * sizeof(double));
    for (int i = 0; i < loadCount; i++) {
        ancfMatPt mp;
        char what[96];
        snprintf(what, sizeof what, "ancfDynamicsStep: t = %g s: loads[%d]", t1, i);
        ancfStatus ls = ancf_resolve(m, loads[i].p, &mp, what, err, errSize);
        if (ls == ANCF_OK)
            ls = ancf_check_range(what, "fx", loads[i].fx, -INFINITY, 1, INFINITY, 1, err, errSize);
        if (ls == ANCF_OK)
            ls = ancf_check_range(what, "fz", loads[i].fz, -INFINITY, 1, INFINITY, 1, err, errSize);
        if (ls != ANCF_OK) return ls;
        ancf_point_add(m, &mp, loads[i].fx, loads[i].fz, d->P);
    }

    /* load scale of the scaled convergence test: the largest nodal load of this step */
    if (m->g != d->wScaleG) updateWeightScale(d); /* ancfMeshSetGravity since the last step */
    double fScale = d->wScale;
    for (int i = 0; i < n; i++)
        if (fabs(d->P[m->coordOf[i]]) > fScale) fScale = fabs(d->P[m->coordOf[i]]);
    for (int p = 0; p < m->nPf; p++) {
        double a = fabs(m->pf[p].fx) > fabs(m->pf[p].fz) ? fabs(m->pf[p].fx) : fabs(m->pf[p].fz);
        if (a > fScale) fScale = a;
    }
    double tolScaled = df->tolLoadFraction * fScale;

    stepBegin(d);
    /* predictor a1 = a0 */
    for (size_t i = 0; i < nc; i++) {
        d->a1[i] = d->a0[i];
        d->q1[i] = d->q0[i] + h * d->v0[i] + 0.5 * h * h * d->a0[i];
        d->v1[i] = d->v0[i] + h * d->a0[i];
    }
    double cM = (1.0 - d->am) / (d->beta * h * h), cK = 1.0 - d->af;
    double cC = (1.0 - d->af) * d->gamma / (d->beta * h);
    double res = INFINITY, prev = INFINITY, step = INFINITY;
    int sinceFactor = 0, exact = 1;
    ancfStatus st = ANCF_OK;
    if (df->scheme == ANCF_SCHEME_MODIFIED_NEWTON) {
        st = iterateFast(d, t1, tolScaled, cM, cK, cC, &rp, &exact, err, errSize);
        res = rp.residual;
    } else
        for (int it = 0;; it++) {
            int bad, where;
            prev = res;
            res = residual(d, &bad, &where);
            if (bad >= 0 || !isfinite(res)) {
                st = nonFinite(m, t1, bad, where, it, err, errSize);
                break;
            }
            logIteration(m, t1, it, res, step);
            int byResidual = res < d->tolRes,
                byScaled = step < df->tolDisplacement && res < tolScaled;
            if (byResidual || byScaled || step < df->tolStep) {
                if (!byResidual && !byScaled) rp.warnings |= 1u << ANCF_WARN_NEWTON_STAGNATED;
                break;
            }
            if (it >= df->maxIterations) {
                st = noConvergence(m, t1, "Newton", df->maxIterations, res, where, step, err,
                                   errSize);
                break;
            }
            /* WHEN_SLOW renews the factor when the step needed slowIterations corrections, or
             * when a correction made the residual grow, counted from the second one on: the
             * first correction with a reused factor meets the load that moved on since the
             * factor was made, and its max-norm residual often rises locally (13 % of the
             * EN 50318 steps) while the next correction still contracts by ~1e-3; renewing
             * there cost 0.13 factorisations/step and bought no iteration */
            int refactor = !d->haveFactor || df->refactor == ANCF_REFACTOR_EVERY_ITERATION ||
                           (df->refactor == ANCF_REFACTOR_EVERY_STEP && it == 0) ||
                           (df->refactor == ANCF_REFACTOR_WHEN_SLOW &&
                            (sinceFactor >= df->slowIterations || (it > 1 && res > prev)));
            if (refactor) {
                if ((st = renewFactor(d, t1, cM, cK, cC, err, errSize)) != ANCF_OK) break;
                sinceFactor = 0;
                rp.factorizations++;
            }
            st = solveWith(d, d->r, d->tmp, err, errSize);
            if (st != ANCF_OK) break;
            /* J dq = -r; a and v follow q through the Newmark relations */
            step = applyCorrection(n, nc, m->dof, d->tmp, d->q1, d->a1, d->v1,
                                   1.0 / (d->beta * h * h), d->gamma / (d->beta * h));
            sinceFactor++;
            rp.iterations++;
        }
    rp.residual = res;
    if (st == ANCF_OK && rp.iterations > df->slowIterations)
        rp.warnings |= 1u << ANCF_WARN_NEWTON_SLOW;
    if (st != ANCF_OK) rp.warnings = 0u; /* warnings belong to accepted steps */
    d->iterations += rp.iterations;
    d->factorizations += rp.factorizations;
    if (rep) *rep = rp;
    if (st != ANCF_OK) { /* q0, v0, a0, f0, the mesh and the factor keep the step's start */
        stepFailed(d);
        return st;
    }
    /* accept: the end state becomes the start of the next step */
    double *sw;
    sw = d->q0;
    d->q0 = d->q1;
    d->q1 = sw;
    sw = d->v0;
    d->v0 = d->v1;
    d->v1 = sw;
    sw = d->a0;
    d->a0 = d->a1;
    d->a1 = sw;
    if (exact) {
        sw = d->f0;
        d->f0 = d->f1;
        d->f1 = sw;
    } else { /* the fast scheme's implied force: (1-af) f1 = (1-am) M a1 - b0 - P */
        for (size_t i = 0; i < nc; i++)
            d->z[i] = -(d->b0[i] + d->P[i]) / (1.0 - d->af);
    }
    d->exactF0 = exact;
    memcpy(m->q, d->q0, nc * sizeof(double));
    memcpy(m->v, d->v0, nc * sizeof(double));
    d->t = t1;
    d->steps++;
    for (int w = 0; w < ANCF_WARN_COUNT; w++)
        if (rp.warnings & (1u << w)) d->warnings[w]++;
    return ANCF_OK;
}
