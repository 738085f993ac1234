/* assemble.c - global force vector and system matrices, and the CHOLMOD factor/solve calls.
 *
 * Sign convention: f = external - internal, so M a = f; the tangent stiffness K = -df/dq and
 * the damping matrix C = -df/dv.  Discrete elements act through S(xi)^T at their material
 * points. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_internal.h"

#if defined(_OPENMP)
#include <omp.h>
#endif

void ancf_point_eval(const ancfMesh *m, const ancfMatPt *mp, const double *q, const double *v,
                     double r[2], double vel[2]) {
    int base = 4 * m->elems[mp->elem].nodeA;
    if (r) {
        const double *e = q + base;
        r[0] = mp->S[0] * e[0] + mp->S[1] * e[2] + mp->S[2] * e[4] + mp->S[3] * e[6];
        r[1] = mp->S[0] * e[1] + mp->S[1] * e[3] + mp->S[2] * e[5] + mp->S[3] * e[7];
    }
    if (vel) {
        const double *e = v + base;
        vel[0] = mp->S[0] * e[0] + mp->S[1] * e[2] + mp->S[2] * e[4] + mp->S[3] * e[6];
        vel[1] = mp->S[0] * e[1] + mp->S[1] * e[3] + mp->S[2] * e[5] + mp->S[3] * e[7];
    }
}

void ancf_point_add(const ancfMesh *m, const ancfMatPt *mp, double fx, double fz, double *f) {
    double *e = f + 4 * m->elems[mp->elem].nodeA;
    for (int k = 0; k < 4; k++) {
        e[2 * k] += mp->S[k] * fx;
        e[2 * k + 1] += mp->S[k] * fz;
    }
}

void ancf_spring_eval(const ancfMesh *m, const ancfSpring *sp, const double *q, const double *v,
                      ancfSpringEval *o) {
    double ra[2], rb[2], va[2] = {0, 0}, vb[2] = {0, 0};
    ancf_point_eval(m, &sp->a, q, v, ra, v ? va : NULL);
    ancf_point_eval(m, &sp->b, q, v, rb, v ? vb : NULL);
    double ux = rb[0] - ra[0], uz = rb[1] - ra[1];
    o->d = sqrt(ux * ux + uz * uz);
    o->ddot = o->d > 1e-12 ? (ux * (vb[0] - va[0]) + uz * (vb[1] - va[1])) / o->d : 0.0;
    double f = sp->def.k * (o->d - sp->def.freeLength) + sp->def.c * o->ddot;
    int taut = 1;
    if (sp->def.law == ANCF_SPRING_TENSION_ONLY) {
        if (sp->forced == 0)
            taut = 0;
        else if (sp->forced < 0)
            taut = o->d > sp->def.freeLength && f > 0.0;
        /* forced == 1 (static active set): the linear law even when pushing */
    }
    o->taut = taut;
    o->f = taut ? f : 0.0;
}

/* y = M_e x of one element without forming M_e (rhoA l times the 4x4 block of ancf.md
 * on each of x and z); a second product y2 = M_e x2 when x2 is not NULL. */
static void massTimes(double rhoA, double l, const double *x, double *y, const double *x2,
                      double *y2) {
    double m = rhoA * l, l1 = l, l2 = l * l;
    const double c[4][4] = {
        {13.0 / 35.0, l1 * (11.0 / 210.0), 9.0 / 70.0, -l1 * (13.0 / 420.0)},
        {l1 * (11.0 / 210.0), l2 * (1.0 / 105.0), l1 * (13.0 / 420.0), -l2 * (1.0 / 140.0)},
        {9.0 / 70.0, l1 * (13.0 / 420.0), 13.0 / 35.0, -l1 * (11.0 / 210.0)},
        {-l1 * (13.0 / 420.0), -l2 * (1.0 / 140.0), -l1 * (11.0 / 210.0), l2 * (1.0 / 105.0)}};
    for (int i = 0; i < 4; i++) {
        double sx = 0.0, sz = 0.0, tx = 0.0, tz = 0.0;
        for (int j = 0; j < 4; j++) {
            sx += c[i][j] * x[2 * j];
            sz += c[i][j] * x[2 * j + 1];
            if (x2) {
                tx += c[i][j] * x2[2 * j];
                tz += c[i][j] * x2[2 * j + 1];
            }
        }
        y[2 * i] = m * sx;
        y[2 * i + 1] = m * sz;
        if (x2) {
            y2[2 * i] = m * tx;
            y2[2 * i + 1] = m * tz;
        }
    }
}

/* A taut spring's force se->f along the line between its ends, added to f: the tension pulls
 * end a towards b and b towards a (nothing when slack or of zero length). */
static void pullEnds(const ancfMesh *m, const ancfSpring *sp, const double *q,
                     const ancfSpringEval *se, double *f) {
    if (!se->taut || se->d <= 1e-12) return;
    double ra[2], rb[2];
    ancf_point_eval(m, &sp->a, q, NULL, ra, NULL);
    ancf_point_eval(m, &sp->b, q, NULL, rb, NULL);
    double nx = (rb[0] - ra[0]) / se->d, nz = (rb[1] - ra[1]) / se->d;
    ancf_point_add(m, &sp->a, se->f * nx, se->f * nz, f);
    ancf_point_add(m, &sp->b, -se->f * nx, -se->f * nz, f);
}

int ancf_force(const ancfMesh *m, const double *q, const double *v, double loadScale,
               const ancfPointLoad *loads, int nloads, int damping, double *f, const double *xm,
               double *ym) {
    int bad = -1;
    double g = m->g * loadScale;
    memset(f, 0, 4 * (size_t)m->nNodes * sizeof(double));
    if (xm) memset(ym, 0, 4 * (size_t)m->nNodes * sizeof(double));
    for (int e = 0; e < m->nElems; e++) {
        const ancfElem *el = &m->elems[e];
        int base = 4 * el->nodeA;
        double F[8], Kv[8], Mv[8], Mx[8];
        int damp = damping && (el->alpha > 0.0 || el->beta > 0.0);
        int dampK = damp && el->beta > 0.0, dampM = damp && el->alpha > 0.0;
        ancf_element_eval(q + base, dampK ? v + base : NULL, el->l, el->lambda0, el->EA, el->EI, F,
                          dampK ? Kv : NULL, NULL, NULL);
        double *fe = f + base;
        for (int k = 0; k < 8; k++)
            fe[k] -= F[k];
        /* consistent gravity -rhoA l g [1/2, l/12, 1/2, -l/12] on z (ancf_element_gravity) */
        double wg = el->rhoA * el->l * g;
        fe[1] -= 0.5 * wg;
        fe[3] -= wg * el->l * (1.0 / 12.0);
        fe[5] -= 0.5 * wg;
        fe[7] += wg * el->l * (1.0 / 12.0);
        /* Rayleigh damping alpha M_e v + beta K_t(q) v, K_t the full tangent; and y = M x
         * in the same pass (cheaper than the sparse product) */
        if (dampM || xm)
            massTimes(el->rhoA, el->l, dampM ? v + base : xm + base, dampM ? Mv : Mx,
                      dampM && xm ? xm + base : NULL, Mx);
        if (dampM)
            for (int k = 0; k < 8; k++)
                fe[k] -= el->alpha * Mv[k];
        if (dampK)
            for (int k = 0; k < 8; k++)
                fe[k] -= el->beta * Kv[k];
        if (xm)
            for (int k = 0; k < 8; k++)
                ym[base + k] += Mx[k];
        if (bad < 0 && !isfinite(F[0] + F[1] + F[2] + F[3] + F[4] + F[5] + F[6] + F[7])) bad = e;
    }
    if (xm) {
        for (int p = 0; p < m->nPm; p++) {
            double a[2];
            ancf_point_eval(m, &m->pm[p].p, xm, NULL, a, NULL);
            ancf_point_add(m, &m->pm[p].p, m->pm[p].m * a[0], m->pm[p].m * a[1], ym);
        }
        for (int i = 0; i < m->nSprings; i++) {
            const ancfSpring *sp = &m->springs[i];
            if (sp->def.mass <= 0.0) continue;
            double a[2], b[2];
            ancf_point_eval(m, &sp->a, xm, NULL, a, NULL);
            ancf_point_eval(m, &sp->b, xm, NULL, b, NULL);
            double hm = 0.5 * sp->def.mass;
            ancf_point_add(m, &sp->a, hm * a[0], hm * a[1], ym);
            ancf_point_add(m, &sp->b, hm * b[0], hm * b[1], ym);
        }
    }
    for (int p = 0; p < m->nPm; p++)
        ancf_point_add(m, &m->pm[p].p, 0.0, -m->pm[p].m * g, f);
    for (int p = 0; p < m->nPf; p++)
        ancf_point_add(m, &m->pf[p].p, loadScale * m->pf[p].fx, loadScale * m->pf[p].fz, f);
    for (int i = 0; i < m->nGs; i++) {
        const ancfGSpring *gs = &m->gs[i];
        const ancfGroundSpringDef *d = &gs->def;
        double r[2], vel[2] = {0, 0};
        ancf_point_eval(m, &gs->p, q, damping ? v : NULL, r, damping ? vel : NULL);
        double fx = loadScale * d->preloadX - d->kx * (r[0] - d->anchorX) - d->cx * vel[0];
        double fz = loadScale * d->preloadZ - d->kz * (r[1] - d->anchorZ) - d->cz * vel[1];
        ancf_point_add(m, &gs->p, fx, fz, f);
    }
    for (int i = 0; i < m->nSprings; i++) {
        const ancfSpring *sp = &m->springs[i];
        ancfSpringEval se;
        ancf_spring_eval(m, sp, q, damping ? v : NULL, &se);
        if (sp->def.mass > 0.0) {
            ancf_point_add(m, &sp->a, 0.0, -0.5 * sp->def.mass * g, f);
            ancf_point_add(m, &sp->b, 0.0, -0.5 * sp->def.mass * g, f);
        }
        pullEnds(m, sp, q, &se, f);
    }
    for (int i = 0; i < nloads; i++) {
        ancfMatPt mp;
        if (ancf_resolve(m, loads[i].p, &mp, "load", NULL, 0) == ANCF_OK)
            ancf_point_add(m, &mp, loads[i].fx, loads[i].fz, f);
    }
    return bad;
}

void ancf_assemble(ancfMesh *m, const double *q, const double *v, double cM, double cK, double cC,
                   double *Ax) {
    size_t nnz = ((const int *)m->A->p)[m->nFree];
    for (size_t k = 0; k < nnz; k++)
        Ax[k] = cM * m->Mx[k] + cC * m->MAx[k];
    /* the element tangents ANCF_BATCH at a time (element_batch.c: the formulas of
     * ancf_element_eval in the same order, vectorised over the elements), added in element
     * order */
    int ne = m->nElems;
    for (int e0 = 0; e0 < ne; e0 += ANCF_BATCH) {
        double E[8 * ANCF_BATCH], K[64 * ANCF_BATCH];
        double L[ANCF_BATCH], LAM[ANCF_BATCH], EA[ANCF_BATCH], EI[ANCF_BATCH];
        for (int j = 0; j < ANCF_BATCH; j++) {
            const ancfElem *el = &m->elems[e0 + j < ne ? e0 + j : ne - 1]; /* padding */
            L[j] = el->l;
            LAM[j] = el->lambda0;
            EA[j] = el->EA;
            EI[j] = el->EI;
            const double *qe = q + 4 * (size_t)el->nodeA;
            for (int k = 0; k < 8; k++)
                E[k * ANCF_BATCH + j] = qe[k];
        }
        ancf_tangent_batch(E, L, LAM, EA, EI, K);
        for (int j = 0; j < ANCF_BATCH && e0 + j < ne; j++) {
            int e = e0 + j;
            double s = cK + cC * m->elems[e].beta;
            if (s == 0.0) continue;
            const int *map = m->elemMap + 64 * e;
            for (int k = 0; k < 64; k++)
                if (map[k] >= 0) Ax[map[k]] += s * K[k * ANCF_BATCH + j];
        }
    }
    for (int i = 0; i < m->nGs; i++) {
        const ancfGSpring *gs = &m->gs[i];
        double kx = cK * gs->def.kx + cC * gs->def.cx, kz = cK * gs->def.kz + cC * gs->def.cz;
        const int *map = m->gsMap + 64 * i;
        const double *S = gs->p.S;
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) {
                int kxx = map[(2 * a) * 8 + 2 * b], kzz = map[(2 * a + 1) * 8 + 2 * b + 1];
                if (kxx >= 0) Ax[kxx] += kx * S[a] * S[b];
                if (kzz >= 0) Ax[kzz] += kz * S[a] * S[b];
            }
    }
    for (int i = 0; i < m->nSprings; i++) {
        const ancfSpring *sp = &m->springs[i];
        ancfSpringEval se;
        ancf_spring_eval(m, sp, q, v, &se);
        if (!se.taut) continue;
        /* d(f n)/du = k n n^T + f/d (I - n n^T); damper c n n^T.  The change of the damper's
         * direction with q is left out (second order in the rotation rate). */
        double Kc[4];
        if (se.d > 1e-12) {
            double ra[2], rb[2];
            ancf_point_eval(m, &sp->a, q, NULL, ra, NULL);
            ancf_point_eval(m, &sp->b, q, NULL, rb, NULL);
            double n[2] = {(rb[0] - ra[0]) / se.d, (rb[1] - ra[1]) / se.d};
            double kn = cK * sp->def.k + cC * sp->def.c, kg = cK * se.f / se.d;
            for (int r = 0; r < 2; r++)
                for (int c = 0; c < 2; c++)
                    Kc[2 * r + c] = kn * n[r] * n[c] + kg * ((r == c) - n[r] * n[c]);
        } else {
            Kc[0] = Kc[3] = cK * sp->def.k;
            Kc[1] = Kc[2] = 0.0;
        }
        /* local 16 coordinates: +S_a on end a, -S_b on end b */
        double sh[8];
        for (int k = 0; k < 4; k++) {
            sh[k] = sp->a.S[k];
            sh[4 + k] = -sp->b.S[k];
        }
        const int *map = m->springMap + 256 * i;
        for (int I = 0; I < 16; I++)
            for (int J = 0; J < 16; J++) {
                int slot = map[I * 16 + J];
                if (slot < 0) continue;
                Ax[slot] += sh[I / 2] * sh[J / 2] * Kc[2 * (I % 2) + J % 2];
            }
    }
}

double ancf_residual_floor(const ancfMesh *m) {
    /* a position is known to ulp(|r|) ~ eps |r|; through the stiffest element (EA/l) that
     * is a force error of EA/l eps |r|; the factor 4 covers the sum over both neighbours
     * and the slopes */
    double kmax = 0.0, rmax = 0.0;
    for (int e = 0; e < m->nElems; e++) {
        const ancfElem *el = &m->elems[e];
        double k = el->EA / el->l;
        kmax = k > kmax ? k : kmax;
    }
    for (int i = 0; i < m->nNodes; i++) {
        double r = fabs(m->q[4 * i]) + fabs(m->q[4 * i + 1]);
        rmax = r > rmax ? r : rmax;
    }
    return 4.0 * kmax * DBL_EPSILON * rmax;
}

void ancf_symv(const ancfMesh *m, const double *Ax, const double *x, double *y) {
    const int *Ap = m->A->p, *Ai = m->A->i;
    memset(y, 0, (size_t)m->nFree * sizeof(double));
    for (int c = 0; c < m->nFree; c++)
        for (int k = Ap[c]; k < Ap[c + 1]; k++) {
            int r = Ai[k];
            y[r] += Ax[k] * x[c];
            if (r != c) y[c] += Ax[k] * x[r];
        }
}

int ancf_argmax_abs(const double *x, int n) {
    /* the first NaN, else the first index of the largest |x|: the largest in four partial
     * maxima (independent chains: max is exact, so their order does not matter), then its
     * first index; one sequential compare chain over n entries was ~4 cycles per entry */
    double m0 = 0.0, m1 = 0.0, m2 = 0.0, m3 = 0.0;
    int nan = 0, i = 0;
    for (; i + 3 < n; i += 4) {
        double a0 = fabs(x[i]), a1 = fabs(x[i + 1]), a2 = fabs(x[i + 2]), a3 = fabs(x[i + 3]);
        nan |= (a0 != a0) | (a1 != a1) | (a2 != a2) | (a3 != a3);
        m0 = a0 > m0 ? a0 : m0;
        m1 = a1 > m1 ? a1 : m1;
        m2 = a2 > m2 ? a2 : m2;
        m3 = a3 > m3 ? a3 : m3;
    }
    for (; i < n; i++) {
        double a = fabs(x[i]);
        nan |= a != a;
        m0 = a > m0 ? a : m0;
    }
    double best = m0 > m1 ? m0 : m1, b2 = m2 > m3 ? m2 : m3;
    best = best > b2 ? best : b2;
    for (i = 0; i < n; i++)
        if (nan ? isnan(x[i]) : fabs(x[i]) == best) return i;
    return 0;
}

ancfStatus ancf_factor(ancfMesh *m, cholmod_factor *L, const double *Ax, const char *who, char *err,
                       size_t errSize) {
    size_t nnz = ((const int *)m->A->p)[m->nFree];
    double *x = m->A->x;
    if (Ax != x) memcpy(x, Ax, nnz * sizeof(double));
    for (size_t k = 0; k < nnz; k++)
        if (!isfinite(x[k])) {
            ancf_set_error(err, errSize, "%s: the system matrix has a non-finite entry", who);
            return ANCF_ENAN;
        }
    int ok = cholmod_factorize(m->A, L, &m->cc);
    int bad = -1;
    double piv = 0.0, diag = 0.0;
    if (!ok || m->cc.status == CHOLMOD_OUT_OF_MEMORY) {
        ancf_set_error(err, errSize, "%s: CHOLMOD factorisation failed (status %d)", who,
                       m->cc.status);
        return ANCF_ENOMEM;
    }
    const int *Ap = m->A->p, *Ai = m->A->i, *Lp = L->p, *perm = L->Perm;
    const double *Lx = L->x;
    if (m->cc.status == CHOLMOD_NOT_POSDEF) bad = (int)L->minor;
    int n = m->nFree;
    for (int j = 0; bad < 0 && j < n; j++) {
        int c = perm ? perm[j] : j;
        double ajj = 0.0;
        int last = Ap[c + 1] - 1;
        if (last >= Ap[c] && Ai[last] == c) ajj = x[last];
        double d = L->is_ll ? Lx[Lp[j]] * Lx[Lp[j]] : Lx[Lp[j]];
        if (!(d > ANCF_PIVOT_TOL * fabs(ajj)) || !(ajj > 0.0)) {
            bad = j;
            piv = d;
            diag = ajj;
        }
    }
    if (bad >= 0) {
        int c = bad < n ? (perm ? perm[bad] : bad) : 0;
        ancf_pivot_error(m, c, m->cc.status != CHOLMOD_NOT_POSDEF, piv, diag, who, err, errSize);
        return ANCF_ESINGULAR;
    }
    return ANCF_OK;
}

void ancf_pivot_error(const ancfMesh *m, int freeIndex, int withSize, double piv, double diag,
                      const char *who, char *err, size_t errSize) {
    char where[128], size[64] = "";
    ancf_coord_name(m, m->coordOf[freeIndex], where, sizeof where);
    if (withSize) snprintf(size, sizeof size, " (pivot %.3g, diagonal %.3g)", piv, diag);
    ancf_set_error(err, errSize,
                   "%s: the matrix is singular or not positive definite at %s%s: is the "
                   "wire supported (fixed coordinates, springs)?",
                   who, where, size);
}

ancfStatus ancf_solve(ancfMesh *m, cholmod_factor *L, const double *b, double *x, char *err,
                      size_t errSize) {
    /* A = P^T L D L^T P from cholmod_factorize (simplicial; LL^T when is_ll): two triangular
     * sweeps over L's columns, written here because cholmod_solve2 allocates per call */
    int n = m->nFree;
    if (L->is_super || L->xtype != CHOLMOD_REAL || (int)L->n != n) {
        ancf_set_error(err, errSize, "ancf_solve: unexpected factor type (supernodal or not real)");
        return ANCF_EINVAL;
    }
    const int *Lp = L->p, *Li = L->i, *Lnz = L->nz, *perm = L->Perm;
    const double *Lx = L->x;
    double *z = m->B->x;
    for (int k = 0; k < n; k++)
        z[k] = b[perm ? perm[k] : k];
    for (int j = 0; j < n; j++) { /* L y = z */
        int p0 = Lp[j], p1 = Lp[j] + Lnz[j];
        if (L->is_ll) z[j] /= Lx[p0];
        double zj = z[j];
        for (int p = p0 + 1; p < p1; p++)
            z[Li[p]] -= Lx[p] * zj;
    }
    if (!L->is_ll)
        for (int j = 0; j < n; j++)
            z[j] /= Lx[Lp[j]];         /* D y = z */
    for (int j = n - 1; j >= 0; j--) { /* L^T y = z */
        /* the sweep is bound by latency, not arithmetic: z[j] needs z[j+1] of the previous
         * column (a band matrix).  So the far entries are summed first, in four independent
         * partial sums, and the first entry (the nearest row: CHOLMOD's row-wise
         * factorisation stores rows in increasing order) is added last */
        int p0 = Lp[j], p1 = Lp[j] + Lnz[j], p = p0 + 2;
        double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
        for (; p + 3 < p1; p += 4) {
            s0 += Lx[p] * z[Li[p]];
            s1 += Lx[p + 1] * z[Li[p + 1]];
            s2 += Lx[p + 2] * z[Li[p + 2]];
            s3 += Lx[p + 3] * z[Li[p + 3]];
        }
        for (; p < p1; p++)
            s0 += Lx[p] * z[Li[p]];
        double s = z[j] - ((s0 + s1) + (s2 + s3));
        if (p0 + 1 < p1) s -= Lx[p0 + 1] * z[Li[p0 + 1]];
        z[j] = L->is_ll ? s / Lx[p0] : s;
    }
    for (int k = 0; k < n; k++)
        x[perm ? perm[k] : k] = z[k];
    return ANCF_OK;
}

/* The fast scheme's force pass (dynamics.c, ANCF_SCHEME_MODIFIED_NEWTON), in three phases:
 *   1. the elements, ANCF_BATCH at a time (element_batch.c), each writing its own 8 entries
 *      of f (elastic, Rayleigh, gravity) and of M a into ef, em (batch-major: entry k of
 *      element e at [8 ANCF_BATCH (e / ANCF_BATCH) + ANCF_BATCH k + e % ANCF_BATCH]);
 *   2. every node sums the right half of the element ending at it and then the left half of
 *      the element starting at it (a fixed order);
 *   3. the discrete items (point masses and forces, ground springs, springs) in their order.
 * Phases 1 and 2 are shared by w->threads threads (OpenMP, a fixed partition of the batches
 * and of the nodes): each output is computed by the same operations whatever the thread that
 * computes it, so 1 and 2 threads give the same bits (tests/ancf/test_fast_scheme.c). */

/* Phase 1 for batches b0 .. b1-1; returns the first element with a non-finite force, or
 * m->nElems.  Cloned like element_batch.c (the gathers and the output combination are
 * vector loops; the same operations in every copy, so the same bits). */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) &&       \
    !defined(ANCF_NO_CLONES)
__attribute__((target_clones("avx512f", "avx2", "default")))
#endif
static int
splitElements(const ancfMesh *m, const ancfSplitWork *w, const double *q, const double *v,
              const double *a, int b0, int b1) {
    int ne = m->nElems, bad = ne;
    double g = m->g;
    for (int b = b0; b < b1; b++) {
        double E[8 * ANCF_BATCH], V[8 * ANCF_BATCH], F[8 * ANCF_BATCH], KV[8 * ANCF_BATCH];
        double A[8 * ANCF_BATCH], MA[8 * ANCF_BATCH], MV[8 * ANCF_BATCH], LAM[ANCF_BATCH];
        const double *mat = w->mat + (size_t)b * 6 * ANCF_BATCH; /* l, EA, EI, rhoA, alpha, beta */
        int e0 = b * ANCF_BATCH;
        for (int j = 0; j < ANCF_BATCH; j++)
            LAM[j] =
                m->elems[e0 + j < ne ? e0 + j : ne - 1].lambda0; /* ancfMeshSetElementLambda0 */
        if (w->firstNode[b] >= 0) { /* consecutive elements of one wire: node j at 4 j */
            size_t base = 4 * (size_t)w->firstNode[b];
            const double *qb = q + base, *vb = v + base, *ab = a + base;
            for (int j = 0; j < ANCF_BATCH; j++)
                for (int k = 0; k < 8; k++) {
                    E[k * ANCF_BATCH + j] = qb[4 * j + k];
                    V[k * ANCF_BATCH + j] = vb[4 * j + k];
                    A[k * ANCF_BATCH + j] = ab[4 * j + k];
                }
        } else
            for (int j = 0; j < ANCF_BATCH; j++) {
                int e = e0 + j < ne ? e0 + j : ne - 1; /* padding: a copy of the last */
                size_t base = 4 * (size_t)m->elems[e].nodeA;
                for (int k = 0; k < 8; k++) {
                    E[k * ANCF_BATCH + j] = q[base + k];
                    V[k * ANCF_BATCH + j] = v[base + k];
                    A[k * ANCF_BATCH + j] = a[base + k];
                }
            }
        const double *L = mat, *EA = mat + ANCF_BATCH, *EI = mat + 2 * ANCF_BATCH,
                     *RA = mat + 3 * ANCF_BATCH, *AL = mat + 4 * ANCF_BATCH,
                     *BE = mat + 5 * ANCF_BATCH;
        ancf_element_batch(E, V, L, LAM, EA, EI, F, KV);
        ancf_mass_batch(A, L, RA, MA);
        ancf_mass_batch(V, L, RA, MV);
        double *fe = w->ef + (size_t)b * 8 * ANCF_BATCH, *me = w->em + (size_t)b * 8 * ANCF_BATCH;
        for (int k = 0; k < 8; k++)
            for (int j = 0; j < ANCF_BATCH; j++) {
                int x = k * ANCF_BATCH + j;
                fe[x] = -F[x] - BE[j] * KV[x] - AL[j] * MV[x];
                me[x] = MA[x];
            }
        /* consistent gravity -rhoA l g [1/2, l/12, 1/2, -l/12] on z (ancf_element_gravity) */
        for (int j = 0; j < ANCF_BATCH; j++) {
            double wg = RA[j] * L[j] * g;
            fe[1 * ANCF_BATCH + j] -= 0.5 * wg;
            fe[3 * ANCF_BATCH + j] -= wg * L[j] * (1.0 / 12.0);
            fe[5 * ANCF_BATCH + j] -= 0.5 * wg;
            fe[7 * ANCF_BATCH + j] += wg * L[j] * (1.0 / 12.0);
        }
        for (int j = 0; j < ANCF_BATCH && e0 + j < ne && bad == ne; j++) {
            double s = 0.0;
            for (int k = 0; k < 8; k++)
                s += F[k * ANCF_BATCH + j];
            if (!isfinite(s)) bad = e0 + j;
        }
    }
    return bad;
}

/* Entry k of element e's output in the batch-major layout of phase 1. */
static inline size_t splitAt(int e, int k) {
    return (size_t)(e / ANCF_BATCH) * 8 * ANCF_BATCH + (size_t)k * ANCF_BATCH + e % ANCF_BATCH;
}

/* Phase 2 for nodes n0 .. n1-1. */
static void splitNodes(const ancfSplitWork *w, int n0, int n1, double *f, double *ma) {
    const double *ef = w->ef, *em = w->em;
    for (int n = n0; n < n1; n++) {
        int er = w->endsAt[n], es = w->startsAt[n];
        double s[4] = {0, 0, 0, 0}, t[4] = {0, 0, 0, 0};
        if (er >= 0)
            for (int k = 0; k < 4; k++) {
                s[k] = ef[splitAt(er, 4 + k)];
                t[k] = em[splitAt(er, 4 + k)];
            }
        if (es >= 0)
            for (int k = 0; k < 4; k++) {
                s[k] += ef[splitAt(es, k)];
                t[k] += em[splitAt(es, k)];
            }
        for (int k = 0; k < 4; k++) {
            f[4 * (size_t)n + k] = s[k];
            ma[4 * (size_t)n + k] = t[k];
        }
    }
}

int ancf_force_split(const ancfMesh *m, const ancfSplitWork *w, const double *q, const double *v,
                     const double *a, double *f, double *ma) {
    int ne = m->nElems, nn = m->nNodes, bad = ne;
    double g = m->g;
#if defined(_OPENMP)
    if (w->threads > 1) {
        int badOf[ANCF_MAX_THREADS];
        for (int t = 0; t < ANCF_MAX_THREADS; t++)
            badOf[t] = ne;
#pragma omp parallel num_threads(w->threads)
        {
            /* thread t of the nt the runtime gave (it may give fewer than asked) takes batches
             * and nodes [t/nt, (t+1)/nt); any partition gives the same outputs */
            int t = omp_get_thread_num(), nt = omp_get_num_threads();
            int b0 = (int)((long)w->batches * t / nt), b1 = (int)((long)w->batches * (t + 1) / nt);
            badOf[t] = splitElements(m, w, q, v, a, b0, b1);
#pragma omp barrier
            splitNodes(w, (int)((long)nn * t / nt), (int)((long)nn * (t + 1) / nt), f, ma);
        }
        for (int t = 0; t < ANCF_MAX_THREADS; t++)
            if (badOf[t] < bad) bad = badOf[t];
    } else
#endif
    {
        bad = splitElements(m, w, q, v, a, 0, w->batches);
        splitNodes(w, 0, nn, f, ma);
    }
    for (int p = 0; p < m->nPm; p++) {
        double r[2];
        ancf_point_eval(m, &m->pm[p].p, a, NULL, r, NULL);
        ancf_point_add(m, &m->pm[p].p, m->pm[p].m * r[0], m->pm[p].m * r[1], ma);
        ancf_point_add(m, &m->pm[p].p, 0.0, -m->pm[p].m * g, f);
    }
    for (int p = 0; p < m->nPf; p++)
        ancf_point_add(m, &m->pf[p].p, m->pf[p].fx, m->pf[p].fz, f);
    for (int i = 0; i < m->nGs; i++) {
        const ancfGSpring *gs = &m->gs[i];
        const ancfGroundSpringDef *d = &gs->def;
        double r[2], vel[2];
        ancf_point_eval(m, &gs->p, q, v, r, vel);
        double fx = d->preloadX - d->kx * (r[0] - d->anchorX) - d->cx * vel[0];
        double fz = d->preloadZ - d->kz * (r[1] - d->anchorZ) - d->cz * vel[1];
        ancf_point_add(m, &gs->p, fx, fz, f);
    }
    for (int i = 0; i < m->nSprings; i++) {
        const ancfSpring *sp = &m->springs[i];
        if (sp->def.mass > 0.0) {
            double ra[2], rb[2], hm = 0.5 * sp->def.mass;
            ancf_point_eval(m, &sp->a, a, NULL, ra, NULL);
            ancf_point_eval(m, &sp->b, a, NULL, rb, NULL);
            ancf_point_add(m, &sp->a, hm * ra[0], hm * ra[1], ma);
            ancf_point_add(m, &sp->b, hm * rb[0], hm * rb[1], ma);
            ancf_point_add(m, &sp->a, 0.0, -hm * g, f);
            ancf_point_add(m, &sp->b, 0.0, -hm * g, f);
        }
        ancfSpringEval se;
        ancf_spring_eval(m, sp, q, v, &se);
        w->taut[i] = (unsigned char)se.taut;
        pullEnds(m, sp, q, &se, f);
    }
    return bad < ne ? bad : -1;
}

ancfStatus ancf_split_init(const ancfMesh *m, int threads, ancfSplitWork *w) {
    memset(w, 0, sizeof *w);
    size_t ne = (size_t)m->nElems, nn = (size_t)m->nNodes;
    w->batches = (m->nElems + ANCF_BATCH - 1) / ANCF_BATCH;
    size_t nb = (size_t)(w->batches ? w->batches : 1);
    w->threads = threads;
    w->ef = malloc(8 * ANCF_BATCH * nb * sizeof(double));
    w->em = malloc(8 * ANCF_BATCH * nb * sizeof(double));
    w->mat = malloc(6 * ANCF_BATCH * nb * sizeof(double));
    w->firstNode = malloc(nb * sizeof(int));
    w->endsAt = malloc((nn ? nn : 1) * sizeof(int));
    w->startsAt = malloc((nn ? nn : 1) * sizeof(int));
    w->taut = calloc(m->nSprings > 0 ? (size_t)m->nSprings : 1, 1);
    if (!w->ef || !w->em || !w->mat || !w->firstNode || !w->endsAt || !w->startsAt || !w->taut) {
        ancf_split_free(w);
        return ANCF_ENOMEM;
    }
    for (size_t n = 0; n < nn; n++)
        w->endsAt[n] = w->startsAt[n] = -1;
    for (int e = 0; e < m->nElems; e++) {
        w->startsAt[m->elems[e].nodeA] = e;
        w->endsAt[m->elems[e].nodeA + 1] = e;
    }
    for (int b = 0; b < w->batches; b++) {
        /* the material of each element (fixed after finalising; lambda0 is read every pass),
         * padded with copies of the last element */
        double *mat = w->mat + (size_t)b * 6 * ANCF_BATCH;
        int e0 = b * ANCF_BATCH, run = e0 + ANCF_BATCH <= m->nElems;
        for (int j = 0; j < ANCF_BATCH; j++) {
            const ancfElem *el = &m->elems[e0 + j < m->nElems ? e0 + j : m->nElems - 1];
            mat[j] = el->l;
            mat[ANCF_BATCH + j] = el->EA;
            mat[2 * ANCF_BATCH + j] = el->EI;
            mat[3 * ANCF_BATCH + j] = el->rhoA;
            mat[4 * ANCF_BATCH + j] = el->alpha;
            mat[5 * ANCF_BATCH + j] = el->beta;
            if (run && (el->wire != m->elems[e0].wire || el->nodeA != m->elems[e0].nodeA + j))
                run = 0;
        }
        w->firstNode[b] = run ? m->elems[e0].nodeA : -1;
    }
    (void)ne;
    return ANCF_OK;
}

void ancf_split_free(ancfSplitWork *w) {
    free(w->ef);
    free(w->em);
    free(w->mat);
    free(w->firstNode);
    free(w->endsAt);
    free(w->startsAt);
    free(w->taut);
    memset(w, 0, sizeof *w);
}
