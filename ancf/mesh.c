/* mesh.c - building a mesh: wires, fixings, discrete elements, their validation, setters.
 *
 * Everything a user can get wrong in a definition is checked here and reported with a
 * message that names the item (wire name, node, spring index) and what was expected. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_internal.h"

ancfStatus ancf_check_ready(const ancfMesh *m, const char *fn, char *err, size_t errSize) {
    if (!m) {
        ancf_set_error(err, errSize, "%s: mesh is NULL", fn);
        return ANCF_EINVAL;
    }
    if (!m->finalized) {
        ancf_set_error(err, errSize, "%s: call ancfMeshFinalize first", fn);
        return ANCF_ESTATE;
    }
    return ANCF_OK;
}

/* Grows an array to hold at least need items (build phase only). */
static int grow(void **p, int *cap, int need, size_t size) {
    if (need <= *cap) return 1;
    int nc = *cap ? *cap * 2 : 16;
    while (nc < need)
        nc *= 2;
    void *np = realloc(*p, (size_t)nc * size);
    if (!np) return 0;
    *p = np;
    *cap = nc;
    return 1;
}

ancfWireDef ancfDefaultWireDef(void) {
    ancfWireDef d;
    memset(&d, 0, sizeof d);
    /* Material defaults: the EN 50318 contact wire (en50318.md: EA = 118 GPa x 150 mm^2,
     * EI = 195 N m^2, 1.35 kg/m) with the commonly quoted Rayleigh pair alpha = 0.0125 1/s,
     * beta = 1e-4 s (en50318.md, a documented modelling choice). */
    d.material.EA = 17.7e6;
    d.material.EI = 195.0;
    d.material.rhoA = 1.35;
    d.material.alpha = 0.0125;
    d.material.beta = 1e-4;
    d.lambda0 = 1.0;
    d.cookie = ANCF_DEF_COOKIE;
    return d;
}

ancfSpringDef ancfDefaultSpringDef(void) {
    ancfSpringDef d;
    memset(&d, 0, sizeof d);
    d.k = 1e5; /* EN 50318 dropper stiffness 100 000 N/m (en50318.md) */
    d.law = ANCF_SPRING_TENSION_ONLY;
    d.a.wire = d.b.wire = -1; /* must be set */
    d.cookie = ANCF_DEF_COOKIE;
    return d;
}

ancfGroundSpringDef ancfDefaultGroundSpringDef(void) {
    ancfGroundSpringDef d;
    memset(&d, 0, sizeof d);
    d.p.wire = -1; /* must be set; all stiffnesses zero until set */
    d.cookie = ANCF_DEF_COOKIE;
    return d;
}

ancfStatus ancfMeshCreate(ancfMesh **out, char *err, size_t errSize) {
    if (!out) {
        ancf_set_error(err, errSize, "ancfMeshCreate: out is NULL");
        return ANCF_EINVAL;
    }
    ancfMesh *m = *out = calloc(1, sizeof *m);
    if (!m) {
        ancf_set_error(err, errSize, "ancfMeshCreate: out of memory");
        return ANCF_ENOMEM;
    }
    m->g = 9.81; /* standard gravity rounded as in en50318.md (w = 1.35 * 9.81 N/m) */
    return ANCF_OK;
}

void ancfMeshDestroy(ancfMesh *m) {
    if (!m) return;
    ancf_release_final(m);
    free(m->q);
    free(m->v);
    free(m->fix);
    free(m->wires);
    free(m->elems);
    free(m->springs);
    free(m->gs);
    free(m->pm);
    free(m->pf);
    free(m);
}

void ancfMeshSetLog(ancfMesh *m, ancfLogFn fn, void *user) {
    if (!m) return;
    m->log = fn;
    m->logUser = user;
}

ancfStatus ancfMeshSetGravity(ancfMesh *m, double g, char *err, size_t errSize) {
    if (!m) {
        ancf_set_error(err, errSize, "ancfMeshSetGravity: mesh is NULL");
        return ANCF_EINVAL;
    }
    if (ancf_check_range("ancfMeshSetGravity", "g", g, -INFINITY, 1, INFINITY, 1, err, errSize) !=
        ANCF_OK)
        return ANCF_EINVAL;
    m->g = g;
    return ANCF_OK;
}

static int checkBuilding(ancfMesh *m, const char *fn, char *err, size_t errSize) {
    if (!m) {
        ancf_set_error(err, errSize, "%s: mesh is NULL", fn);
        return 0;
    }
    if (m->finalized) {
        ancf_set_error(err, errSize,
                       "%s: the mesh is finalised; its structure can no longer change", fn);
        return 0;
    }
    return 1;
}

static const char *wname(const ancfMesh *m, int w) {
    return (w >= 0 && w < m->nWires && m->wires[w].name[0]) ? m->wires[w].name : "(unnamed)";
}

/* Status of an add: EINVAL for a NULL mesh, ESTATE for a finalised one. */
static ancfStatus buildingStatus(const ancfMesh *m) { return m ? ANCF_ESTATE : ANCF_EINVAL; }

ancfStatus ancfMeshAddWire(ancfMesh *m, const ancfWireDef *def, int *index, char *err,
                           size_t errSize) {
    if (index) *index = -1;
    if (!checkBuilding(m, "ancfMeshAddWire", err, errSize)) return buildingStatus(m);
    ancfStatus st = ANCF_CHECK_DEF(def, "ancfMeshAddWire", "ancfWireDef", err, errSize);
    if (st != ANCF_OK) return st;
    char ctx[128], field[64];
    snprintf(ctx, sizeof ctx, "ancfMeshAddWire: wire '%s'", def->name ? def->name : "(unnamed)");
    int n = def->nodeCount;
    if ((st = ancf_check_int(ctx, "ancfWireDef.nodeCount", n, 2, LONG_MAX, err, errSize)) !=
        ANCF_OK)
        return st;
    if (!def->x || !def->z) {
        ancf_set_error(err, errSize, "%s: ancfWireDef.%s is NULL, expected %d positions", ctx,
                       def->x ? "z" : "x", n);
        return ANCF_EINVAL;
    }
    const ancfMaterial *mt = &def->material;
    const double inf = INFINITY;
    if ((st = ancf_check_range(ctx, "ancfWireDef.material.EA", mt->EA, 0, 1, inf, 1, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_range(ctx, "ancfWireDef.material.EI", mt->EI, 0, 0, inf, 1, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_range(ctx, "ancfWireDef.material.rhoA", mt->rhoA, 0, 1, inf, 1, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_range(ctx, "ancfWireDef.material.alpha", mt->alpha, 0, 0, inf, 1, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_range(ctx, "ancfWireDef.material.beta", mt->beta, 0, 0, inf, 1, err,
                               errSize)) != ANCF_OK)
        return st;
    const double *arrays[4] = {def->x, def->z, def->slopeX, def->slopeZ};
    static const char *arrayNames[4] = {"x", "z", "slopeX", "slopeZ"};
    for (int k = 0; k < n; k++) {
        for (int a = 0; a < 4; a++) {
            if (!arrays[a]) continue;
            snprintf(field, sizeof field, "ancfWireDef.%s[%d]", arrayNames[a], k);
            if ((st = ancf_check_range(ctx, field, arrays[a][k], -inf, 1, inf, 1, err, errSize)) !=
                ANCF_OK)
                return st;
        }
        if (def->slopeX && def->slopeZ && !(hypot(def->slopeX[k], def->slopeZ[k]) > 1e-6)) {
            ancf_set_error(err, errSize,
                           "%s: node %d has a zero slope (dx/ds, dz/ds) = (%g, %g); expected a "
                           "tangent of length ~1",
                           ctx, k, def->slopeX[k], def->slopeZ[k]);
            return ANCF_EINVAL;
        }
    }
    for (int j = 0; j + 1 < n; j++) {
        double l = hypot(def->x[j + 1] - def->x[j], def->z[j + 1] - def->z[j]);
        if (!(l > 1e-9)) {
            ancf_set_error(err, errSize,
                           "%s: element %d (nodes %d-%d) has length %g m, expected > 0 "
                           "(coincident nodes)",
                           ctx, j, j, j + 1, l);
            return ANCF_EINVAL;
        }
        if (def->elementLambda0)
            snprintf(field, sizeof field, "ancfWireDef.elementLambda0[%d]", j);
        else
            snprintf(field, sizeof field, "ancfWireDef.lambda0");
        double lam = def->elementLambda0 ? def->elementLambda0[j] : def->lambda0;
        if ((st = ancf_check_range(ctx, field, lam, 0, 1, 1.5, 0, err, errSize)) != ANCF_OK)
            return st;
    }
    if (!grow((void **)&m->wires, &m->capWires, m->nWires + 1, sizeof(ancfWire)) ||
        !grow((void **)&m->elems, &m->capElems, m->nElems + n - 1, sizeof(ancfElem))) {
        ancf_set_error(err, errSize, "ancfMeshAddWire: out of memory");
        return ANCF_ENOMEM;
    }
    /* node arrays share one capacity: fix (1 per node), q and v (4 per node) */
    if (m->nNodes + n > m->capNodes) {
        int nc = m->capNodes ? m->capNodes : 16;
        while (nc < m->nNodes + n)
            nc *= 2;
        int *nf = realloc(m->fix, (size_t)nc * sizeof(int));
        if (nf) m->fix = nf;
        double *nq = realloc(m->q, 4 * (size_t)nc * sizeof(double));
        if (nq) m->q = nq;
        double *nv = realloc(m->v, 4 * (size_t)nc * sizeof(double));
        if (nv) m->v = nv;
        if (!nf || !nq || !nv) goto oom;
        m->capNodes = nc;
    }
    {
        int w = m->nWires;
        ancfWire *wr = &m->wires[w];
        memset(wr, 0, sizeof *wr);
        wr->firstNode = m->nNodes;
        wr->nodeCount = n;
        wr->firstElem = m->nElems;
        wr->mat = *mt;
        snprintf(wr->name, sizeof wr->name, "%s", def->name ? def->name : "");
        double s = 0.0;
        for (int k = 0; k < n; k++) {
            int node = m->nNodes + k;
            double *q = m->q + 4 * node;
            q[0] = def->x[k];
            q[1] = def->z[k];
            /* slope from the polyline: the unit tangent of the adjacent chords' average */
            double tx, tz;
            int ka = k > 0 ? k - 1 : k, kb = k < n - 1 ? k + 1 : k;
            tx = def->x[kb] - def->x[ka];
            tz = def->z[kb] - def->z[ka];
            double tn = hypot(tx, tz);
            q[2] = def->slopeX ? def->slopeX[k] : tx / tn;
            q[3] = def->slopeZ ? def->slopeZ[k] : tz / tn;
            memset(m->v + 4 * node, 0, 4 * sizeof(double));
            m->fix[node] = 0;
            if (k + 1 < n) {
                ancfElem *el = &m->elems[m->nElems + k];
                el->wire = w;
                el->nodeA = node;
                el->l = hypot(def->x[k + 1] - def->x[k], def->z[k + 1] - def->z[k]);
                el->s0 = s;
                el->lambda0 = def->elementLambda0 ? def->elementLambda0[k] : def->lambda0;
                el->EA = mt->EA;
                el->EI = mt->EI;
                el->rhoA = mt->rhoA;
                el->alpha = mt->alpha;
                el->beta = mt->beta;
                s += el->l;
            }
        }
        wr->length = s;
        m->nNodes += n;
        m->nElems += n - 1;
        m->nWires++;
        if (index) *index = w;
        return ANCF_OK;
    }
oom:
    ancf_set_error(err, errSize, "ancfMeshAddWire: out of memory");
    return ANCF_ENOMEM;
}

int ancfWireNode(const ancfMesh *m, int wire, int k) {
    if (!m || wire < 0 || wire >= m->nWires || k < 0 || k >= m->wires[wire].nodeCount) return -1;
    return m->wires[wire].firstNode + k;
}

int ancfWireNodeCount(const ancfMesh *m, int wire) {
    if (!m || wire < 0 || wire >= m->nWires) return -1;
    return m->wires[wire].nodeCount;
}

double ancfWireLength(const ancfMesh *m, int wire) {
    if (!m || wire < 0 || wire >= m->nWires) return NAN;
    return m->wires[wire].length;
}

double ancfWireNodeS(const ancfMesh *m, int wire, int k) {
    if (!m || wire < 0 || wire >= m->nWires || k < 0 || k >= m->wires[wire].nodeCount) return NAN;
    const ancfWire *w = &m->wires[wire];
    if (k == w->nodeCount - 1) return w->length;
    return m->elems[w->firstElem + k].s0;
}

ancfStatus ancf_resolve(const ancfMesh *m, ancfPoint p, ancfMatPt *mp, const char *what, char *err,
                        size_t errSize) {
    if (p.wire < 0 || p.wire >= m->nWires) {
        ancf_set_error(err, errSize, "%s: unknown wire %d (the mesh has %d wires)", what, p.wire,
                       m->nWires);
        return ANCF_EINVAL;
    }
    const ancfWire *w = &m->wires[p.wire];
    double tol = 1e-9 * (1.0 + w->length);
    if (!isfinite(p.s) || p.s < -tol || p.s > w->length + tol) {
        ancf_set_error(err, errSize, "%s: s = %g m is outside wire '%s' (0 .. %g m)", what, p.s,
                       wname(m, p.wire), w->length);
        return ANCF_EINVAL;
    }
    /* binary search for the element with s0 <= s */
    int lo = 0, hi = w->nodeCount - 2;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (m->elems[w->firstElem + mid].s0 <= p.s)
            lo = mid;
        else
            hi = mid - 1;
    }
    const ancfElem *el = &m->elems[w->firstElem + lo];
    double xi = (p.s - el->s0) / el->l;
    if (xi < 0.0) xi = 0.0;
    if (xi > 1.0) xi = 1.0;
    mp->elem = w->firstElem + lo;
    mp->xi = xi;
    ancf_shape(xi, el->l, mp->S, NULL, NULL);
    return ANCF_OK;
}

ancfStatus ancfMeshFixNode(ancfMesh *m, int node, int mask, char *err, size_t errSize) {
    if (!checkBuilding(m, "ancfMeshFixNode", err, errSize)) return buildingStatus(m);
    if (node < 0 || node >= m->nNodes) {
        ancf_set_error(err, errSize,
                       "ancfMeshFixNode: node %d does not exist (the mesh has %d nodes)", node,
                       m->nNodes);
        return ANCF_EINVAL;
    }
    if (mask & ~ANCF_FIX_ALL) {
        ancf_set_error(err, errSize,
                       "ancfMeshFixNode: node %d: mask 0x%x has bits outside ANCF_FIX_ALL", node,
                       (unsigned)mask);
        return ANCF_EINVAL;
    }
    m->fix[node] |= mask;
    return ANCF_OK;
}

ancfStatus ancfMeshAddSpring(ancfMesh *m, const ancfSpringDef *def, int *index, char *err,
                             size_t errSize) {
    if (index) *index = -1;
    if (!checkBuilding(m, "ancfMeshAddSpring", err, errSize)) return buildingStatus(m);
    ancfStatus st = ANCF_CHECK_DEF(def, "ancfMeshAddSpring", "ancfSpringDef", err, errSize);
    if (st != ANCF_OK) return st;
    int i = m->nSprings;
    char ctx[96], what[160];
    snprintf(ctx, sizeof ctx, "ancfMeshAddSpring: spring %d", i);
    ancfSpring sp;
    memset(&sp, 0, sizeof sp);
    snprintf(what, sizeof what, "%s: ancfSpringDef.a", ctx);
    if ((st = ancf_resolve(m, def->a, &sp.a, what, err, errSize)) != ANCF_OK) return st;
    snprintf(what, sizeof what, "%s: ancfSpringDef.b", ctx);
    if ((st = ancf_resolve(m, def->b, &sp.b, what, err, errSize)) != ANCF_OK) return st;
    const double inf = INFINITY;
    if ((st = ancf_check_range(ctx, "ancfSpringDef.k", def->k, 0, 1, inf, 1, err, errSize)) !=
            ANCF_OK ||
        (st = ancf_check_range(ctx, "ancfSpringDef.c", def->c, 0, 0, inf, 1, err, errSize)) !=
            ANCF_OK ||
        (st = ancf_check_range(ctx, "ancfSpringDef.freeLength", def->freeLength, 0, 0, inf, 1, err,
                               errSize)) != ANCF_OK ||
        (st = ancf_check_range(ctx, "ancfSpringDef.mass", def->mass, 0, 0, inf, 1, err, errSize)) !=
            ANCF_OK)
        return st;
    if (def->law != ANCF_SPRING_LINEAR && def->law != ANCF_SPRING_TENSION_ONLY) {
        ancf_set_error(err, errSize,
                       "%s: ancfSpringDef.law = %d, expected ANCF_SPRING_LINEAR or "
                       "ANCF_SPRING_TENSION_ONLY",
                       ctx, (int)def->law);
        return ANCF_EINVAL;
    }
    if (!grow((void **)&m->springs, &m->capSprings, i + 1, sizeof(ancfSpring))) {
        ancf_set_error(err, errSize, "ancfMeshAddSpring: out of memory");
        return ANCF_ENOMEM;
    }
    sp.def = *def;
    sp.forced = -1;
    m->springs[i] = sp;
    m->nSprings++;
    if (index) *index = i;
    return ANCF_OK;
}

ancfStatus ancfMeshAddGroundSpring(ancfMesh *m, const ancfGroundSpringDef *def, int *index,
                                   char *err, size_t errSize) {
    if (index) *index = -1;
    if (!checkBuilding(m, "ancfMeshAddGroundSpring", err, errSize)) return buildingStatus(m);
    ancfStatus st =
        ANCF_CHECK_DEF(def, "ancfMeshAddGroundSpring", "ancfGroundSpringDef", err, errSize);
    if (st != ANCF_OK) return st;
    int i = m->nGs;
    char ctx[96], what[160];
    snprintf(ctx, sizeof ctx, "ancfMeshAddGroundSpring: ground spring %d", i);
    snprintf(what, sizeof what, "%s: ancfGroundSpringDef.p", ctx);
    ancfGSpring g;
    if ((st = ancf_resolve(m, def->p, &g.p, what, err, errSize)) != ANCF_OK) return st;
    const double inf = INFINITY;
    const double vals[8] = {def->anchorX, def->anchorZ, def->kx,       def->kz,
                            def->cx,      def->cz,      def->preloadX, def->preloadZ};
    static const char *names[8] = {"ancfGroundSpringDef.anchorX",  "ancfGroundSpringDef.anchorZ",
                                   "ancfGroundSpringDef.kx",       "ancfGroundSpringDef.kz",
                                   "ancfGroundSpringDef.cx",       "ancfGroundSpringDef.cz",
                                   "ancfGroundSpringDef.preloadX", "ancfGroundSpringDef.preloadZ"};
    for (int k = 0; k < 8; k++) {
        int nonNegative = k >= 2 && k < 6; /* stiffnesses and dampers */
        st = ancf_check_range(ctx, names[k], vals[k], nonNegative ? 0 : -inf, !nonNegative, inf, 1,
                              err, errSize);
        if (st != ANCF_OK) return st;
    }
    if (!grow((void **)&m->gs, &m->capGs, i + 1, sizeof(ancfGSpring))) {
        ancf_set_error(err, errSize, "ancfMeshAddGroundSpring: out of memory");
        return ANCF_ENOMEM;
    }
    g.def = *def;
    m->gs[i] = g;
    m->nGs++;
    if (index) *index = i;
    return ANCF_OK;
}

ancfStatus ancfMeshAddPointMass(ancfMesh *m, ancfPoint p, double mass, int *index, char *err,
                                size_t errSize) {
    if (index) *index = -1;
    if (!checkBuilding(m, "ancfMeshAddPointMass", err, errSize)) return buildingStatus(m);
    int i = m->nPm;
    char what[96];
    snprintf(what, sizeof what, "ancfMeshAddPointMass: point mass %d", i);
    ancfPMass pm;
    ancfStatus st = ancf_resolve(m, p, &pm.p, what, err, errSize);
    if (st != ANCF_OK) return st;
    if ((st = ancf_check_range(what, "mass", mass, 0, 0, INFINITY, 1, err, errSize)) != ANCF_OK)
        return st;
    if (!grow((void **)&m->pm, &m->capPm, i + 1, sizeof(ancfPMass))) {
        ancf_set_error(err, errSize, "ancfMeshAddPointMass: out of memory");
        return ANCF_ENOMEM;
    }
    pm.m = mass;
    m->pm[i] = pm;
    m->nPm++;
    if (index) *index = i;
    return ANCF_OK;
}

/* Both components of a force finite; EINVAL naming ctx and the component. */
static ancfStatus checkForce(const char *ctx, double fx, double fz, char *err, size_t errSize) {
    ancfStatus st = ancf_check_range(ctx, "fx", fx, -INFINITY, 1, INFINITY, 1, err, errSize);
    if (st == ANCF_OK)
        st = ancf_check_range(ctx, "fz", fz, -INFINITY, 1, INFINITY, 1, err, errSize);
    return st;
}

ancfStatus ancfMeshAddPointForce(ancfMesh *m, ancfPoint p, double fx, double fz, int *index,
                                 char *err, size_t errSize) {
    if (index) *index = -1;
    if (!checkBuilding(m, "ancfMeshAddPointForce", err, errSize)) return buildingStatus(m);
    int i = m->nPf;
    char what[96];
    snprintf(what, sizeof what, "ancfMeshAddPointForce: point force %d", i);
    ancfPForce pf;
    ancfStatus st = ancf_resolve(m, p, &pf.p, what, err, errSize);
    if (st != ANCF_OK) return st;
    if ((st = checkForce(what, fx, fz, err, errSize)) != ANCF_OK) return st;
    if (!grow((void **)&m->pf, &m->capPf, i + 1, sizeof(ancfPForce))) {
        ancf_set_error(err, errSize, "ancfMeshAddPointForce: out of memory");
        return ANCF_ENOMEM;
    }
    pf.fx = fx;
    pf.fz = fz;
    m->pf[i] = pf;
    m->nPf++;
    if (index) *index = i;
    return ANCF_OK;
}

/* ---- values that may change after finalising ---- */

ancfStatus ancfMeshSetSpringFreeLength(ancfMesh *m, int spring, double freeLength, char *err,
                                       size_t errSize) {
    if (!m || spring < 0 || spring >= m->nSprings) {
        ancf_set_error(err, errSize, "ancfMeshSetSpringFreeLength: spring %d does not exist",
                       spring);
        return ANCF_EINVAL;
    }
    char ctx[96];
    snprintf(ctx, sizeof ctx, "ancfMeshSetSpringFreeLength: spring %d", spring);
    ancfStatus st =
        ancf_check_range(ctx, "freeLength", freeLength, 0, 0, INFINITY, 1, err, errSize);
    if (st != ANCF_OK) return st;
    m->springs[spring].def.freeLength = freeLength;
    return ANCF_OK;
}

/* An existing ground spring and two finite values named na, nb. */
static ancfStatus checkGs(ancfMesh *m, int gs, const char *fn, double a, const char *na, double b,
                          const char *nb, char *err, size_t errSize) {
    if (!m || gs < 0 || gs >= m->nGs) {
        ancf_set_error(err, errSize, "%s: ground spring %d does not exist", fn, gs);
        return ANCF_EINVAL;
    }
    char ctx[128];
    snprintf(ctx, sizeof ctx, "%s: ground spring %d", fn, gs);
    ancfStatus st = ancf_check_range(ctx, na, a, -INFINITY, 1, INFINITY, 1, err, errSize);
    if (st == ANCF_OK) st = ancf_check_range(ctx, nb, b, -INFINITY, 1, INFINITY, 1, err, errSize);
    return st;
}

ancfStatus ancfMeshSetGroundSpringPreload(ancfMesh *m, int gs, double fx, double fz, char *err,
                                          size_t errSize) {
    ancfStatus st =
        checkGs(m, gs, "ancfMeshSetGroundSpringPreload", fx, "fx", fz, "fz", err, errSize);
    if (st != ANCF_OK) return st;
    m->gs[gs].def.preloadX = fx;
    m->gs[gs].def.preloadZ = fz;
    return ANCF_OK;
}

ancfStatus ancfMeshSetGroundSpringAnchor(ancfMesh *m, int gs, double x, double z, char *err,
                                         size_t errSize) {
    ancfStatus st = checkGs(m, gs, "ancfMeshSetGroundSpringAnchor", x, "x", z, "z", err, errSize);
    if (st != ANCF_OK) return st;
    m->gs[gs].def.anchorX = x;
    m->gs[gs].def.anchorZ = z;
    return ANCF_OK;
}

ancfStatus ancfMeshSetPointForce(ancfMesh *m, int pf, double fx, double fz, char *err,
                                 size_t errSize) {
    if (!m || pf < 0 || pf >= m->nPf) {
        ancf_set_error(err, errSize, "ancfMeshSetPointForce: point force %d does not exist", pf);
        return ANCF_EINVAL;
    }
    char ctx[96];
    snprintf(ctx, sizeof ctx, "ancfMeshSetPointForce: point force %d", pf);
    ancfStatus st = checkForce(ctx, fx, fz, err, errSize);
    if (st != ANCF_OK) return st;
    m->pf[pf].fx = fx;
    m->pf[pf].fz = fz;
    return ANCF_OK;
}

ancfStatus ancfMeshSetElementLambda0(ancfMesh *m, int wire, int element, double lambda0, char *err,
                                     size_t errSize) {
    if (!m || wire < 0 || wire >= m->nWires) {
        ancf_set_error(err, errSize, "ancfMeshSetElementLambda0: unknown wire %d", wire);
        return ANCF_EINVAL;
    }
    const ancfWire *w = &m->wires[wire];
    if (element < 0 || element >= w->nodeCount - 1) {
        ancf_set_error(err, errSize,
                       "ancfMeshSetElementLambda0: wire '%s' has no element %d (0..%d)",
                       wname(m, wire), element, w->nodeCount - 2);
        return ANCF_EINVAL;
    }
    char ctx[128];
    snprintf(ctx, sizeof ctx, "ancfMeshSetElementLambda0: wire '%s' element %d", wname(m, wire),
             element);
    ancfStatus st = ancf_check_range(ctx, "lambda0", lambda0, 0, 1, 1.5, 0, err, errSize);
    if (st != ANCF_OK) return st;
    m->elems[w->firstElem + element].lambda0 = lambda0;
    return ANCF_OK;
}

/* ---- sizes and state ---- */

int ancfMeshNodeCount(const ancfMesh *m) { return m ? m->nNodes : 0; }
int ancfMeshElementCount(const ancfMesh *m) { return m ? m->nElems : 0; }
int ancfMeshDofCount(const ancfMesh *m) {
    if (!m) return 0;
    if (m->finalized) return m->nFree;
    int n = 0;
    for (int i = 0; i < m->nNodes; i++)
        for (int c = 0; c < 4; c++)
            n += !(m->fix[i] & (1 << c));
    return n;
}
int ancfMeshSpringCount(const ancfMesh *m) { return m ? m->nSprings : 0; }

void ancfMeshGetState(const ancfMesh *m, double *q, double *v) {
    if (!m) return;
    if (q) memcpy(q, m->q, 4 * (size_t)m->nNodes * sizeof(double));
    if (v) memcpy(v, m->v, 4 * (size_t)m->nNodes * sizeof(double));
}

ancfStatus ancfMeshSetState(ancfMesh *m, const double *q, const double *v, char *err,
                            size_t errSize) {
    if (!m) {
        ancf_set_error(err, errSize, "ancfMeshSetState: mesh is NULL");
        return ANCF_EINVAL;
    }
    int n = 4 * m->nNodes;
    for (int i = 0; i < n; i++) {
        if ((q && !isfinite(q[i])) || (v && !isfinite(v[i]))) {
            char where[96];
            ancf_coord_name(m, i, where, sizeof where);
            ancf_set_error(err, errSize, "ancfMeshSetState: %s = %g is not a finite number", where,
                           q && !isfinite(q[i]) ? q[i] : v[i]);
            return ANCF_EINVAL;
        }
    }
    if (q) memcpy(m->q, q, (size_t)n * sizeof(double));
    if (v) memcpy(m->v, v, (size_t)n * sizeof(double));
    return ANCF_OK;
}

void ancf_coord_name(const ancfMesh *m, int c, char *buf, size_t n) {
    static const char *cn[4] = {"x", "z", "dx/ds", "dz/ds"};
    int node = c / 4;
    for (int w = 0; w < m->nWires; w++) {
        const ancfWire *wr = &m->wires[w];
        if (node >= wr->firstNode && node < wr->firstNode + wr->nodeCount) {
            snprintf(buf, n, "node %d (%s) of wire %d '%s' (s = %g m)", node - wr->firstNode,
                     cn[c % 4], w, wname(m, w), ancfWireNodeS(m, w, node - wr->firstNode));
            return;
        }
    }
    snprintf(buf, n, "coordinate %d", c);
}
