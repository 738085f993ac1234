/* pattern.c - ancfMeshFinalize: numbering of the free coordinates, the sparse pattern of
 * the system matrices, the slot maps of every element, CHOLMOD's symbolic analysis (once per
 * pattern) and the constant mass matrix. */
#include <stdlib.h>
#include <string.h>

#include "ancf_internal.h"

static int cmpKey(const void *a, const void *b) {
    long long x = *(const long long *)a, y = *(const long long *)b;
    return (x > y) - (x < y);
}

/* The 8 global coordinates of the element a material point lies on. */
static void elemCoords(const ancfMesh *m, int elem, int *idx) {
    int base = 4 * m->elems[elem].nodeA;
    for (int k = 0; k < 8; k++)
        idx[k] = base + k;
}

/* Appends the upper-triangle pairs of the free coordinates among idx[0..n-1]. */
static long long addPairs(const ancfMesh *m, const int *idx, int n, long long *keys, long long nk) {
    for (int i = 0; i < n; i++) {
        int r = m->dof[idx[i]];
        if (r < 0) continue;
        for (int j = 0; j < n; j++) {
            int c = m->dof[idx[j]];
            if (c < 0 || r > c) continue;
            keys[nk++] = (long long)c * m->nFree + r;
        }
    }
    return nk;
}

/* Slot of (row r, col c), r <= c, in the compressed columns of A. */
static int slotOf(const cholmod_sparse *A, int r, int c) {
    const int *Ap = A->p, *Ai = A->i;
    int lo = Ap[c], hi = Ap[c + 1] - 1;
    while (lo <= hi) {
        int mid = (lo + hi) / 2;
        if (Ai[mid] == r) return mid;
        if (Ai[mid] < r)
            lo = mid + 1;
        else
            hi = mid - 1;
    }
    return -1;
}

static void buildMap(const ancfMesh *m, const int *idx, int n, int *map) {
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            int r = m->dof[idx[i]], c = m->dof[idx[j]];
            map[i * n + j] = (r < 0 || c < 0 || r > c) ? -1 : slotOf(m->A, r, c);
        }
}

/* Adds a local matrix through its slot map; the map keeps one triangle of the free block. */
static void scatter(double *Ax, const int *map, const double *Ml, int n, double s) {
    for (int k = 0; k < n * n; k++)
        if (map[k] >= 0) Ax[map[k]] += s * Ml[k];
}

static void pointMass(const ancfMatPt *p, double mass, double *Ml) {
    memset(Ml, 0, 64 * sizeof(double));
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double v = mass * p->S[i] * p->S[j];
            Ml[(2 * i) * 8 + 2 * j] = v;
            Ml[(2 * i + 1) * 8 + 2 * j + 1] = v;
        }
}

/* The upper-triangle pattern of the free coordinates in the current numbering: every pair
 * that shares an element or a spring (point items lie on elements). */
static cholmod_sparse *buildPattern(ancfMesh *m) {
    int n = m->nFree;
    long long maxKeys = 64LL * m->nElems + 256LL * m->nSprings;
    long long *keys = malloc((size_t)maxKeys * sizeof(long long));
    if (!keys) return NULL;
    long long nk = 0;
    int idx[16];
    for (int e = 0; e < m->nElems; e++) {
        elemCoords(m, e, idx);
        nk = addPairs(m, idx, 8, keys, nk);
    }
    for (int s = 0; s < m->nSprings; s++) {
        elemCoords(m, m->springs[s].a.elem, idx);
        elemCoords(m, m->springs[s].b.elem, idx + 8);
        nk = addPairs(m, idx, 16, keys, nk);
    }
    qsort(keys, (size_t)nk, sizeof(long long), cmpKey);
    long long nu = 0;
    for (long long k = 0; k < nk; k++)
        if (nu == 0 || keys[k] != keys[nu - 1]) keys[nu++] = keys[k];
    cholmod_sparse *A =
        cholmod_allocate_sparse((size_t)n, (size_t)n, (size_t)nu, 1, 1, 1, CHOLMOD_REAL, &m->cc);
    if (A) {
        int *Ap = A->p, *Ai = A->i;
        memset(Ap, 0, (size_t)(n + 1) * sizeof(int));
        for (long long k = 0; k < nu; k++) {
            int c = (int)(keys[k] / n), r = (int)(keys[k] % n);
            Ap[c + 1]++;
            Ai[k] = r; /* keys are sorted by column, then row */
        }
        for (int c = 0; c < n; c++)
            Ap[c + 1] += Ap[c];
        memset(A->x, 0, (size_t)nu * sizeof(double));
    }
    free(keys);
    return A;
}

/* Frees what ancfMeshFinalize made (also what a failed one left, so that it can be retried). */
void ancf_release_final(ancfMesh *m) {
    if (m->ccStarted) {
        if (m->A) cholmod_free_sparse(&m->A, &m->cc);
        if (m->L) cholmod_free_factor(&m->L, &m->cc);
        if (m->B) cholmod_free_dense(&m->B, &m->cc);
        cholmod_finish(&m->cc);
        m->ccStarted = 0;
    }
    free(m->dof);
    free(m->coordOf);
    free(m->fwork);
    free(m->rwork);
    free(m->elemMap);
    free(m->springMap);
    free(m->gsMap);
    free(m->pmMap);
    free(m->Mx);
    free(m->MAx);
    m->dof = m->coordOf = m->elemMap = m->springMap = m->gsMap = m->pmMap = NULL;
    m->fwork = m->rwork = m->Mx = m->MAx = NULL;
}

/* Largest half-bandwidth [coordinates] for which the band numbering is kept (band.c: the
 * blocked sweeps' products are kd long; the EN 50318 line needs 15).  [choice] */
#define ANCF_BAND_MAX 32

static const int *gDegree; /* for cmpDegree (qsort has no user pointer) */
static int cmpDegree(const void *a, const void *b) {
    int x = *(const int *)a, y = *(const int *)b;
    if (gDegree[x] != gDegree[y]) return gDegree[x] - gDegree[y];
    return x - y;
}

/* Breadth-first levels from r among the unvisited nodes (mark[] != stamp); the nodes in
 * order into q; returns the count and the first index of the last level in *lastStart and the
 * number of levels in *levels. */
static int bfs(const int *xadj, const int *adj, int r, int *mark, int stamp, int *q, int *lastStart,
               int *levels) {
    int head = 0, tail = 0, lv = 0, levelStart = 0;
    q[tail++] = r;
    mark[r] = stamp;
    while (head < tail) {
        int levelEnd = tail;
        levelStart = head;
        lv++;
        for (; head < levelEnd; head++)
            for (int k = xadj[q[head]]; k < xadj[q[head] + 1]; k++)
                if (mark[adj[k]] != stamp) {
                    mark[adj[k]] = stamp;
                    q[tail++] = adj[k];
                }
    }
    *lastStart = levelStart;
    *levels = lv;
    return tail;
}

/* Renumbers the free coordinates node by node in the reverse Cuthill-McKee order of the node
 * graph (nodes joined by an element or a spring), each component from a pseudo-peripheral
 * node (George & Liu 1979), neighbours by increasing degree.  Returns 0, or -1 when out of
 * memory (nothing changed). */
static int bandOrder(ancfMesh *m) {
    int nn = m->nNodes, ne = m->nElems, ns = m->nSprings;
    size_t maxEdges = 2 * (size_t)ne + 24 * (size_t)ns;
    long long *keys = malloc((maxEdges ? maxEdges : 1) * sizeof(long long));
    int *xadj = calloc((size_t)nn + 1, sizeof(int)), *adj = NULL;
    int *mark = calloc((size_t)nn, sizeof(int)), *q = malloc((size_t)nn * sizeof(int));
    int *order = malloc((size_t)nn * sizeof(int)), *deg = calloc((size_t)nn, sizeof(int));
    int rc = -1;
    if (!keys || !xadj || !mark || !q || !order || !deg) goto done;
    size_t nk = 0;
    for (int e = 0; e < ne; e++) {
        int a = m->elems[e].nodeA;
        keys[nk++] = (long long)a * nn + a + 1;
        keys[nk++] = (long long)(a + 1) * nn + a;
    }
    for (int s = 0; s < ns; s++) {
        int v[4] = {m->elems[m->springs[s].a.elem].nodeA, m->elems[m->springs[s].a.elem].nodeA + 1,
                    m->elems[m->springs[s].b.elem].nodeA, m->elems[m->springs[s].b.elem].nodeA + 1};
        for (int i = 0; i < 4; i++)
            for (int j = 0; j < 4; j++)
                if (v[i] != v[j]) keys[nk++] = (long long)v[i] * nn + v[j];
    }
    qsort(keys, nk, sizeof(long long), cmpKey);
    size_t nu = 0;
    for (size_t k = 0; k < nk; k++)
        if (nu == 0 || keys[k] != keys[nu - 1]) keys[nu++] = keys[k];
    adj = malloc((nu ? nu : 1) * sizeof(int));
    if (!adj) goto done;
    for (size_t k = 0; k < nu; k++) {
        xadj[keys[k] / nn + 1]++;
        adj[k] = (int)(keys[k] % nn); /* sorted by node, then neighbour */
    }
    for (int i = 0; i < nn; i++) {
        deg[i] = xadj[i + 1];
        xadj[i + 1] += xadj[i];
    }
    int stamp = 0, count = 0;
    for (int s0 = 0; s0 < nn; s0++) {
        if (mark[s0] < 0) continue; /* numbered */
        /* pseudo-peripheral node of s0's component: from the last level's node of least
         * degree while the number of levels grows */
        int r = s0, levels = 0, size = 0;
        for (int tries = 0; tries < 8; tries++) {
            int lastStart, lv;
            size = bfs(xadj, adj, r, mark, ++stamp, q, &lastStart, &lv);
            if (lv <= levels) break;
            levels = lv;
            int best = q[lastStart];
            for (int k = lastStart; k < size; k++)
                if (deg[q[k]] < deg[best]) best = q[k];
            if (best == r) break;
            r = best;
        }
        /* Cuthill-McKee from r; mark -1: numbered */
        int head = count, tail = count;
        order[tail++] = r;
        mark[r] = -1;
        gDegree = deg;
        while (head < tail) {
            int u = order[head++], first = tail;
            for (int k = xadj[u]; k < xadj[u + 1]; k++)
                if (mark[adj[k]] >= 0) {
                    mark[adj[k]] = -1;
                    order[tail++] = adj[k];
                }
            qsort(order + first, (size_t)(tail - first), sizeof(int), cmpDegree);
        }
        count = tail;
        (void)size;
    }
    /* reversed; the free coordinates of each node in their order x, z, dx/ds, dz/ds */
    int k = 0;
    for (int i = nn - 1; i >= 0; i--)
        for (int c = 4 * order[i]; c < 4 * order[i] + 4; c++)
            if (m->dof[c] >= 0) {
                m->dof[c] = k;
                m->coordOf[k++] = c;
            }
    rc = 0;
done:
    free(keys);
    free(xadj);
    free(adj);
    free(mark);
    free(q);
    free(order);
    free(deg);
    return rc;
}

ancfStatus ancfMeshFinalize(ancfMesh *m, char *err, size_t errSize) {
    if (!m) {
        ancf_set_error(err, errSize, "ancfMeshFinalize: mesh is NULL");
        return ANCF_EINVAL;
    }
    if (m->finalized) {
        ancf_set_error(err, errSize, "ancfMeshFinalize: the mesh is already finalised");
        return ANCF_ESTATE;
    }
    if (m->nWires == 0) {
        ancf_set_error(err, errSize, "ancfMeshFinalize: the mesh has no wire");
        return ANCF_EINVAL;
    }
    ancf_release_final(m);
    int nc = 4 * m->nNodes;
    m->dof = malloc((size_t)nc * sizeof(int));
    m->fwork = malloc((size_t)nc * sizeof(double));
    if (!m->dof || !m->fwork) goto oom;
    m->nFree = 0;
    for (int i = 0; i < nc; i++)
        m->dof[i] = (m->fix[i / 4] & (1 << (i % 4))) ? -1 : m->nFree++;
    if (m->nFree == 0) {
        ancf_set_error(err, errSize,
                       "ancfMeshFinalize: every coordinate is fixed; nothing to solve");
        return ANCF_EINVAL;
    }
    int n = m->nFree;
    m->coordOf = malloc((size_t)n * sizeof(int));
    m->rwork = malloc((size_t)n * sizeof(double));
    if (!m->coordOf || !m->rwork) goto oom;
    for (int i = 0; i < nc; i++)
        if (m->dof[i] >= 0) m->coordOf[m->dof[i]] = i;

    /* CHOLMOD: simplicial LDL' (faster than supernodal at this size, ancf.md), quiet */
    cholmod_start(&m->cc);
    m->ccStarted = 1;
    m->cc.print = 0;
    m->cc.supernodal = CHOLMOD_SIMPLICIAL;
    m->cc.error_handler = NULL;

    /* The numbering of the free coordinates: node by node in the reverse Cuthill-McKee order
     * of the node graph (bandOrder) when that puts every entry of A within ANCF_BAND_MAX of
     * the diagonal (a line: the catenary's wires side by side), so that the dynamics solve
     * with the banded copy of the factor (band.c); otherwise the fill-reducing ordering
     * (AMD/METIS, CHOLMOD's choice).  Either way the free coordinates are renumbered in that
     * order and analysed with the natural ordering: cholmod_factorize then works on our
     * matrix directly instead of building a permuted copy at every factorisation (no
     * allocation in a step) */
    if (bandOrder(m) != 0) goto oom;
    cholmod_sparse *A0 = buildPattern(m);
    if (!A0) goto oom;
    int kd = 0;
    {
        const int *Ap = A0->p, *Ai = A0->i;
        for (int c = 0; c < n; c++)
            if (Ap[c + 1] > Ap[c] && c - Ai[Ap[c]] > kd) kd = c - Ai[Ap[c]];
    }
    m->bandKD = kd <= ANCF_BAND_MAX ? kd : 0;
    if (m->bandKD == 0) {
        cholmod_factor *L0 = cholmod_analyze(A0, &m->cc);
        cholmod_free_sparse(&A0, &m->cc);
        if (!L0) {
            ancf_set_error(err, errSize, "ancfMeshFinalize: CHOLMOD analysis failed (status %d)",
                           m->cc.status);
            return m->cc.status == CHOLMOD_OUT_OF_MEMORY ? ANCF_ENOMEM : ANCF_EINVAL;
        }
        /* new free index k takes the old index Perm[k] */
        const int *perm = L0->Perm;
        int *oldCoord = malloc((size_t)n * sizeof(int));
        if (!oldCoord) {
            cholmod_free_factor(&L0, &m->cc);
            goto oom;
        }
        memcpy(oldCoord, m->coordOf, (size_t)n * sizeof(int));
        for (int k = 0; k < n; k++) {
            int c = oldCoord[perm ? perm[k] : k];
            m->coordOf[k] = c;
            m->dof[c] = k;
        }
        free(oldCoord);
        cholmod_free_factor(&L0, &m->cc);
    } else
        cholmod_free_sparse(&A0, &m->cc);
    m->cc.nmethods = 1;
    m->cc.method[0].ordering = CHOLMOD_NATURAL;
    m->cc.postorder = 0;
    m->A = buildPattern(m);
    if (!m->A) goto oom;
    size_t nu = ((const int *)m->A->p)[n];

    /* slot maps: elements and point items use their element's 8 coordinates */
    int idx[16];
    m->elemMap = malloc((size_t)(64 * m->nElems) * sizeof(int));
    m->springMap = malloc((size_t)(256 * (m->nSprings ? m->nSprings : 1)) * sizeof(int));
    m->gsMap = malloc((size_t)(64 * (m->nGs ? m->nGs : 1)) * sizeof(int));
    m->pmMap = malloc((size_t)(64 * (m->nPm ? m->nPm : 1)) * sizeof(int));
    m->Mx = calloc(nu, sizeof(double));
    m->MAx = calloc(nu, sizeof(double));
    if (!m->elemMap || !m->springMap || !m->gsMap || !m->pmMap || !m->Mx || !m->MAx) goto oom;
    for (int e = 0; e < m->nElems; e++) {
        elemCoords(m, e, idx);
        buildMap(m, idx, 8, m->elemMap + 64 * e);
    }
    for (int s = 0; s < m->nSprings; s++) {
        elemCoords(m, m->springs[s].a.elem, idx);
        elemCoords(m, m->springs[s].b.elem, idx + 8);
        buildMap(m, idx, 16, m->springMap + 256 * s);
    }
    for (int g = 0; g < m->nGs; g++) {
        elemCoords(m, m->gs[g].p.elem, idx);
        buildMap(m, idx, 8, m->gsMap + 64 * g);
    }
    for (int p = 0; p < m->nPm; p++) {
        elemCoords(m, m->pm[p].p.elem, idx);
        buildMap(m, idx, 8, m->pmMap + 64 * p);
    }

    /* constant mass matrix: consistent element masses, point masses m S^T S, spring masses
     * lumped half at each end (ancf.h) */
    double Ml[64];
    for (int e = 0; e < m->nElems; e++) {
        const ancfElem *el = &m->elems[e];
        ancf_element_mass(el->rhoA, el->l, Ml);
        scatter(m->Mx, m->elemMap + 64 * e, Ml, 8, 1.0);
        scatter(m->MAx, m->elemMap + 64 * e, Ml, 8, el->alpha);
    }
    for (int p = 0; p < m->nPm; p++) {
        pointMass(&m->pm[p].p, m->pm[p].m, Ml);
        scatter(m->Mx, m->pmMap + 64 * p, Ml, 8, 1.0);
    }
    for (int s = 0; s < m->nSprings; s++) {
        const ancfSpring *sp = &m->springs[s];
        if (sp->def.mass <= 0.0) continue;
        const int *map = m->springMap + 256 * s;
        double Ma[64], Mb[64];
        pointMass(&sp->a, 0.5 * sp->def.mass, Ma);
        pointMass(&sp->b, 0.5 * sp->def.mass, Mb);
        for (int i = 0; i < 8; i++)
            for (int j = 0; j < 8; j++) {
                int ka = map[i * 16 + j], kb = map[(8 + i) * 16 + 8 + j];
                if (ka >= 0) m->Mx[ka] += Ma[i * 8 + j];
                if (kb >= 0) m->Mx[kb] += Mb[i * 8 + j];
            }
    }

    /* symbolic analysis once, in the fill-reducing numbering found above */
    memcpy(m->A->x, m->Mx, nu * sizeof(double));
    m->L = cholmod_analyze(m->A, &m->cc);
    m->B = cholmod_zeros((size_t)n, 1, CHOLMOD_REAL, &m->cc);
    if (!m->L || !m->B) {
        ancf_set_error(err, errSize, "ancfMeshFinalize: CHOLMOD analysis failed (status %d)",
                       m->cc.status);
        return m->cc.status == CHOLMOD_OUT_OF_MEMORY ? ANCF_ENOMEM : ANCF_EINVAL;
    }
    m->finalized = 1;
    return ANCF_OK;
oom:
    ancf_set_error(err, errSize, "ancfMeshFinalize: out of memory");
    return ANCF_ENOMEM;
}
