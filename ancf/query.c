/* query.c - what a user reads off a mesh: positions at material points, the arc coordinate
 * under a given x, spring states and energies. */
#include <math.h>
#include <string.h>

#include "ancf_internal.h"

ancfStatus ancfWireEval(const ancfMesh *m, ancfPoint p, double r[2], double t[2], double v[2],
                        char *err, size_t errSize) {
    if (!m) {
        ancf_set_error(err, errSize, "ancfWireEval: mesh is NULL");
        return ANCF_EINVAL;
    }
    ancfMatPt mp;
    ancfStatus st = ancf_resolve(m, p, &mp, "ancfWireEval", err, errSize);
    if (st != ANCF_OK) return st;
    ancf_point_eval(m, &mp, m->q, m->v, r, v);
    if (t) {
        const ancfElem *el = &m->elems[mp.elem];
        const double *e = m->q + 4 * el->nodeA;
        double dS[4];
        ancf_shape(mp.xi, el->l, NULL, dS, NULL);
        t[0] = dS[0] * e[0] + dS[1] * e[2] + dS[2] * e[4] + dS[3] * e[6];
        t[1] = dS[0] * e[1] + dS[1] * e[3] + dS[2] * e[5] + dS[3] * e[7];
    }
    return ANCF_OK;
}

/* x(xi) of an element minus x0, and its derivative in xi. */
static double elemX(const ancfElem *el, const double *e, double xi, double x0, double *dx) {
    double S[4], dS[4];
    ancf_shape(xi, el->l, S, dS, NULL);
    *dx = el->l * (dS[0] * e[0] + dS[1] * e[2] + dS[2] * e[4] + dS[3] * e[6]);
    return S[0] * e[0] + S[1] * e[2] + S[2] * e[4] + S[3] * e[6] - x0;
}

/* Solves x(xi) = x0 in one element whose end values bracket x0: safeguarded Newton. */
static double solveInElem(const ancfElem *el, const double *e, double x0) {
    double lo = 0.0, hi = 1.0, d;
    double flo = elemX(el, e, lo, x0, &d);
    double xa = e[0], xb = e[4];
    double xi = (xb != xa) ? (x0 - xa) / (xb - xa) : 0.5;
    for (int it = 0; it < 60; it++) {
        double f = elemX(el, e, xi, x0, &d);
        if (fabs(f) < 1e-13 * (1.0 + fabs(x0))) break;
        if ((f < 0) == (flo < 0)) {
            lo = xi;
            flo = f;
        } else
            hi = xi;
        double nx = d != 0.0 ? xi - f / d : -1.0;
        xi = (nx > lo && nx < hi) ? nx : 0.5 * (lo + hi);
        if (hi - lo < 1e-15) break;
    }
    return xi;
}

ancfStatus ancfWireLocateX(const ancfMesh *m, int wire, double x, double *s, char *err,
                           size_t errSize) {
    if (!m || wire < 0 || wire >= m->nWires) {
        ancf_set_error(err, errSize, "ancfWireLocateX: unknown wire %d", wire);
        return ANCF_EINVAL;
    }
    ancfStatus st =
        ancf_check_range("ancfWireLocateX", "x", x, -INFINITY, 1, INFINITY, 1, err, errSize);
    if (st != ANCF_OK) return st;
    const ancfWire *w = &m->wires[wire];
    int ne = w->nodeCount - 1;
    const double *q = m->q;
    double x0 = q[4 * w->firstNode], x1 = q[4 * (w->firstNode + ne)];
    int found = -1;
    int inc = x1 >= x0;
    /* nearly horizontal wires have monotone node x: bisect over the nodes */
    if ((inc && x >= x0 && x <= x1) || (!inc && x <= x0 && x >= x1)) {
        int lo = 0, hi = ne - 1;
        while (lo < hi) {
            int mid = (lo + hi + 1) / 2;
            double xm = q[4 * (w->firstNode + mid)];
            if (inc ? xm <= x : xm >= x)
                lo = mid;
            else
                hi = mid - 1;
        }
        double xa = q[4 * (w->firstNode + lo)], xb = q[4 * (w->firstNode + lo + 1)];
        if ((x - xa) * (x - xb) <= 0.0) found = lo;
    }
    /* otherwise the first element whose ends bracket x */
    for (int j = 0; found < 0 && j < ne; j++) {
        double xa = q[4 * (w->firstNode + j)], xb = q[4 * (w->firstNode + j + 1)];
        if ((x - xa) * (x - xb) <= 0.0) found = j;
    }
    if (found < 0) {
        ancf_set_error(err, errSize, "ancfWireLocateX: x = %g m is outside wire %d (%g .. %g m)", x,
                       wire, x0 < x1 ? x0 : x1, x0 < x1 ? x1 : x0);
        return ANCF_EINVAL;
    }
    const ancfElem *el = &m->elems[w->firstElem + found];
    double xi = solveInElem(el, q + 4 * el->nodeA, x);
    if (s) *s = el->s0 + xi * el->l;
    return ANCF_OK;
}

void ancfSpringState(const ancfMesh *m, int spring, double *length, double *force) {
    if (!m || spring < 0 || spring >= m->nSprings) {
        if (length) *length = NAN;
        if (force) *force = NAN;
        return;
    }
    ancfSpringEval se;
    ancf_spring_eval(m, &m->springs[spring], m->q, m->v, &se);
    if (length) *length = se.d;
    if (force) *force = se.f;
}

void ancfGroundSpringForce(const ancfMesh *m, int gs, double f[2]) {
    if (!m || gs < 0 || gs >= m->nGs) {
        f[0] = f[1] = NAN;
        return;
    }
    const ancfGSpring *g = &m->gs[gs];
    double r[2], v[2];
    ancf_point_eval(m, &g->p, m->q, m->v, r, v);
    f[0] = g->def.preloadX - g->def.kx * (r[0] - g->def.anchorX) - g->def.cx * v[0];
    f[1] = g->def.preloadZ - g->def.kz * (r[1] - g->def.anchorZ) - g->def.cz * v[1];
}

void ancfMeshEnergy(const ancfMesh *m, double *kinetic, double *elastic, double *springs,
                    double *gravity) {
    double T = 0.0, U = 0.0, Us = 0.0, V = 0.0;
    if (!m) return;
    for (int e = 0; e < m->nElems; e++) {
        const ancfElem *el = &m->elems[e];
        const double *qe = m->q + 4 * el->nodeA, *ve = m->v + 4 * el->nodeA;
        double M[64], F[8], Q[8], u;
        ancf_element_mass(el->rhoA, el->l, M);
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++)
                T += 0.5 * ve[i] * M[i * 8 + j] * ve[j];
        ancf_element_eval(qe, NULL, el->l, el->lambda0, el->EA, el->EI, F, NULL, NULL, &u);
        U += u;
        /* gravity potential = -(consistent gravity load) . e, zero at z = 0 */
        ancf_element_gravity(el->rhoA, el->l, m->g, Q);
        for (int k = 0; k < 8; k++)
            V -= Q[k] * qe[k];
    }
    for (int p = 0; p < m->nPm; p++) {
        double r[2], v[2];
        ancf_point_eval(m, &m->pm[p].p, m->q, m->v, r, v);
        T += 0.5 * m->pm[p].m * (v[0] * v[0] + v[1] * v[1]);
        V += m->pm[p].m * m->g * r[1];
    }
    for (int i = 0; i < m->nSprings; i++) {
        const ancfSpring *sp = &m->springs[i];
        ancfSpringEval se;
        ancf_spring_eval(m, sp, m->q, NULL, &se);
        double ext = se.d - sp->def.freeLength;
        if (sp->def.law == ANCF_SPRING_LINEAR || ext > 0.0) Us += 0.5 * sp->def.k * ext * ext;
        if (sp->def.mass > 0.0) {
            const ancfMatPt *ends[2] = {&sp->a, &sp->b};
            for (int k = 0; k < 2; k++) {
                double r[2], v[2];
                ancf_point_eval(m, ends[k], m->q, m->v, r, v);
                T += 0.25 * sp->def.mass * (v[0] * v[0] + v[1] * v[1]);
                V += 0.5 * sp->def.mass * m->g * r[1];
            }
        }
    }
    for (int i = 0; i < m->nGs; i++) {
        const ancfGroundSpringDef *d = &m->gs[i].def;
        double r[2];
        ancf_point_eval(m, &m->gs[i].p, m->q, NULL, r, NULL);
        double dx = r[0] - d->anchorX, dz = r[1] - d->anchorZ;
        Us += 0.5 * (d->kx * dx * dx + d->kz * dz * dz) - d->preloadX * dx - d->preloadZ * dz;
    }
    if (kinetic) *kinetic = T;
    if (elastic) *elastic = U;
    if (springs) *springs = Us;
    if (gravity) *gravity = V;
}
