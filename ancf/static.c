/* static.c - static equilibrium: Newton-Raphson on K_t dq = f with load stepping (gravity,
 * point forces, preloads and the extra loads grow in equal increments; the pre-strain of
 * the wires is there from the start) and an active set for the tension-only springs: a
 * Newton solve keeps each spring's state fixed, then springs that went slack or taut are
 * switched and the solve repeated until the set settles. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_internal.h"

/* The residual tolerance: tolResidual is raised to the roundoff floor of the mesh
 * (ancf_residual_floor: 4 max(EA/l) eps max|r|, positions far from the origin cannot be
 * resolved finer than their ulp, which the stiff axial springs turn into force). */

ancfStaticDef ancfDefaultStaticDef(void) {
    ancfStaticDef o;
    memset(&o, 0, sizeof o);
    o.loadSteps = 1;
    o.maxIterations = 50;
    o.tolResidual = 1e-6;
    o.tolStep = 1e-10;
    o.maxActiveSetSweeps = 20;
    o.cookie = ANCF_DEF_COOKIE;
    return o;
}

/* Every field of a static definition (the pointer checked by the caller). */
static ancfStatus checkDef(const ancfStaticDef *o, char *err, size_t errSize) {
    const char *fn = "ancfStaticSolve";
    ancfStatus st;
    if ((st = ancf_check_int(fn, "ancfStaticDef.loadSteps", o->loadSteps, 1, 10000, err,
                             errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfStaticDef.maxIterations", o->maxIterations, 1, 1000, err,
                             errSize)) != ANCF_OK ||
        (st = ancf_check_range(fn, "ancfStaticDef.tolResidual", o->tolResidual, 0, 1, INFINITY, 1,
                               err, errSize)) != ANCF_OK ||
        (st = ancf_check_range(fn, "ancfStaticDef.tolStep", o->tolStep, 0, 1, INFINITY, 1, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfStaticDef.maxActiveSetSweeps", o->maxActiveSetSweeps, 1, 1000,
                             err, errSize)) != ANCF_OK ||
        (st = ancf_check_int(fn, "ancfStaticDef.loadCount", o->loadCount, 0, LONG_MAX, err,
                             errSize)) != ANCF_OK)
        return st;
    if (o->loadCount > 0 && !o->loads) {
        ancf_set_error(err, errSize,
                       "ancfStaticSolve: ancfStaticDef.loads is NULL with loadCount = %d",
                       o->loadCount);
        return ANCF_EINVAL;
    }
    return ANCF_OK;
}

/* One Newton solve at a fixed load scale and active set. */
static ancfStatus newton(ancfMesh *m, double *q, const double *v, double scale,
                         const ancfPointLoad *loads, int nloads, const ancfStaticDef *o, int *iters,
                         double *res, char *err, size_t errSize) {
    double *f = m->fwork, *r = m->rwork;
    int n = m->nFree;
    double step = INFINITY, floor = ancf_residual_floor(m);
    double tolRes = o->tolResidual > floor ? o->tolResidual : floor;
    for (int it = 0;; it++) {
        int bad = ancf_force(m, q, v, scale, loads, nloads, 0, f, NULL, NULL);
        for (int i = 0; i < n; i++)
            r[i] = f[m->coordOf[i]];
        int im = ancf_argmax_abs(r, n);
        *res = fabs(r[im]);
        if (bad >= 0 || !isfinite(*res)) {
            char where[128];
            ancf_coord_name(m, m->coordOf[im], where, sizeof where);
            ancf_set_error(err, errSize,
                           "ancfStaticSolve: non-finite force at load scale %g, iteration %d "
                           "(element %d, %s)",
                           scale, it, bad, where);
            return ANCF_ENAN;
        }
        if (*res < tolRes && step < o->tolStep) return ANCF_OK;
        if (it >= o->maxIterations) {
            char where[128];
            ancf_coord_name(m, m->coordOf[im], where, sizeof where);
            ancf_set_error(err, errSize,
                           "ancfStaticSolve: Newton did not converge in %d iterations at load "
                           "scale %g: residual %.3g N at %s, last step %.3g m",
                           o->maxIterations, scale, *res, where, step);
            return ANCF_ENOCONV;
        }
        ancf_assemble(m, q, v, 0.0, 1.0, 0.0, m->A->x);
        ancfStatus st = ancf_factor(m, m->L, m->A->x, "ancfStaticSolve", err, errSize);
        if (st != ANCF_OK) return st;
        st = ancf_solve(m, m->L, r, r, err, errSize);
        if (st != ANCF_OK) return st;
        step = fabs(r[ancf_argmax_abs(r, n)]);
        if (!isfinite(step)) {
            ancf_set_error(err, errSize, "ancfStaticSolve: non-finite Newton step at load scale %g",
                           scale);
            return ANCF_ENAN;
        }
        for (int i = 0; i < n; i++)
            q[m->coordOf[i]] += r[i];
        (*iters)++;
        if (m->log) {
            char line[128];
            snprintf(line, sizeof line,
                     "static: load scale %g iteration %d: residual %.3e N, "
                     "step %.3e m",
                     scale, it, *res, step);
            m->log(m->logUser, line);
        }
    }
}

ancfStatus ancfStaticSolve(ancfMesh *m, const ancfStaticDef *def, ancfStaticReport *rep, char *err,
                           size_t errSize) {
    if (rep) memset(rep, 0, sizeof *rep);
    ancfStatus ready = ancf_check_ready(m, "ancfStaticSolve", err, errSize);
    if (ready != ANCF_OK) return ready;
    ancfStatus st = ANCF_CHECK_DEF(def, "ancfStaticSolve", "ancfStaticDef", err, errSize);
    if (st == ANCF_OK) st = checkDef(def, err, errSize);
    if (st != ANCF_OK) return st;
    ancfStaticDef o = *def;
    for (int i = 0; i < o.loadCount; i++) {
        ancfMatPt mp;
        char what[96];
        snprintf(what, sizeof what, "ancfStaticSolve: ancfStaticDef.loads[%d]", i);
        if ((st = ancf_resolve(m, o.loads[i].p, &mp, what, err, errSize)) != ANCF_OK) return st;
        if ((st = ancf_check_range(what, "fx", o.loads[i].fx, -INFINITY, 1, INFINITY, 1, err,
                                   errSize)) != ANCF_OK ||
            (st = ancf_check_range(what, "fz", o.loads[i].fz, -INFINITY, 1, INFINITY, 1, err,
                                   errSize)) != ANCF_OK)
            return st;
    }
    size_t nc = 4 * (size_t)m->nNodes;
    double *q = malloc(nc * sizeof(double));
    double *v = calloc(nc, sizeof(double));
    ancfPointLoad *sl = malloc((size_t)(o.loadCount > 0 ? o.loadCount : 1) * sizeof *sl);
    if (!q || !v || !sl) {
        free(q);
        free(v);
        free(sl);
        ancf_set_error(err, errSize, "ancfStaticSolve: out of memory");
        return ANCF_ENOMEM;
    }
    memcpy(q, m->q, nc * sizeof(double));

    /* start the active set from the current geometry */
    for (int i = 0; i < m->nSprings; i++) {
        ancfSpring *sp = &m->springs[i];
        if (sp->def.law != ANCF_SPRING_TENSION_ONLY) continue;
        ancfSpringEval se;
        sp->forced = -1;
        ancf_spring_eval(m, sp, q, NULL, &se);
        sp->forced = se.d > sp->def.freeLength;
    }
    ancfStaticReport r;
    memset(&r, 0, sizeof r);
    int settled = 0;
    for (int sweep = 0; sweep < o.maxActiveSetSweeps && st == ANCF_OK; sweep++) {
        int k0 = sweep == 0 ? 1 : o.loadSteps; /* later sweeps at full load */
        for (int k = k0; k <= o.loadSteps && st == ANCF_OK; k++) {
            double scale = (double)k / o.loadSteps;
            for (int i = 0; i < o.loadCount; i++) {
                sl[i] = o.loads[i];
                sl[i].fx *= scale;
                sl[i].fz *= scale;
            }
            st = newton(m, q, v, scale, sl, o.loadCount, &o, &r.iterations, &r.residual, err,
                        errSize);
            r.loadSteps += st == ANCF_OK;
        }
        r.activeSetSweeps = sweep + 1;
        if (sweep > 0) r.warnings |= 1u << ANCF_WARN_ACTIVE_SET;
        if (st != ANCF_OK) break;
        int changes = 0;
        for (int i = 0; i < m->nSprings; i++) {
            ancfSpring *sp = &m->springs[i];
            if (sp->def.law != ANCF_SPRING_TENSION_ONLY) continue;
            ancfSpringEval se;
            ancf_spring_eval(m, sp, q, NULL, &se);
            int taut = se.d > sp->def.freeLength;
            if (taut != sp->forced) {
                sp->forced = taut;
                changes++;
            }
        }
        if (changes == 0) {
            settled = 1;
            break;
        }
    }
    if (st == ANCF_OK && !settled) {
        ancf_set_error(err, errSize,
                       "ancfStaticSolve: the set of slack tension-only springs did not settle in "
                       "%d sweeps",
                       o.maxActiveSetSweeps);
        st = ANCF_ENOCONV;
    }
    for (int i = 0; i < m->nSprings; i++) {
        ancfSpring *sp = &m->springs[i];
        if (sp->def.law == ANCF_SPRING_TENSION_ONLY && sp->forced == 0) r.slackSprings++;
        sp->forced = -1;
    }
    if (st == ANCF_OK) {
        memcpy(m->q, q, nc * sizeof(double));
        memset(m->v, 0, nc * sizeof(double));
    }
    if (rep) *rep = r;
    free(q);
    free(v);
    free(sl);
    return st;
}
