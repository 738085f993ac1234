/* ancf_internal.h - data structures shared by the files of ancf/ (not installed).
 *
 * Storage: every node has 4 coordinates [x, z, dx/ds, dz/ds] at 4*node in q and v; the
 * nodes of a wire are consecutive, so element j of a wire joins nodes firstNode+j and
 * firstNode+j+1 and its 8 coordinates are q[4*nodeA .. 4*nodeA+7].  The free coordinates
 * are numbered 0..nFree-1 (dof[]); the sparse matrices hold the upper triangle of the free
 * block in CHOLMOD's compressed-column form (stype = 1). */
#ifndef ANCF_INTERNAL_H
#define ANCF_INTERNAL_H

#include <cholmod.h>

#include "ancf.h"
#include "ancf_element.h"

#define ANCF_NAME_MAX 48

/* The value every ancfDefault...Def() function puts into the def's cookie field. */
#define ANCF_DEF_COOKIE 0x0CA7E7A7

/* status.c: the error text and the checks that write it ---------------------------------- */

/* Writes a printf-style message of at most errSize - 1 characters into err (nothing when err
 * is NULL or errSize is 0).  The one way an ancf function fills the caller's buffer. */
void ancf_set_error(char *err, size_t errSize, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Puts prefix in front of the message a callee already wrote into err (e.g. the stage of
 * form finding, the time of a step). */
void ancf_prefix_error(char *err, size_t errSize, const char *prefix);
/* ANCF_OK when v is finite and inside the interval lo..hi (each end open or closed), else
 * EINVAL with "ctx: field = v is out of range, expected [lo, hi]" or "... is not a finite
 * number" (ctx may be NULL: the message starts with field, e.g. "ancfDynamicsDef.h"). */
ancfStatus ancf_check_range(const char *ctx, const char *field, double v, double lo, int loOpen,
                            double hi, int hiOpen, char *err, size_t errSize);
/* The same for an integer in the closed range [lo, hi] (hi = LONG_MAX: no upper bound). */
ancfStatus ancf_check_int(const char *ctx, const char *field, long v, long lo, long hi, char *err,
                          size_t errSize);
/* ANCF_OK when def is not NULL and its cookie says it was made by its Default function; else
 * EINVAL naming the function fn, the type and its Default function.  Use ANCF_CHECK_DEF. */
ancfStatus ancf_check_def(const void *def, int cookie, const char *fn, const char *type, char *err,
                          size_t errSize);
#define ANCF_CHECK_DEF(def, fn, type, err, errSize)                                                \
    ancf_check_def((def), (def) ? (def)->cookie : 0, (fn), (type), (err), (errSize))

typedef struct ancfWire {
    int firstNode, nodeCount; /* nodes firstNode .. firstNode+nodeCount-1 */
    int firstElem;            /* elements firstElem .. firstElem+nodeCount-2 */
    double length;            /* reference length [m] */
    ancfMaterial mat;
    char name[ANCF_NAME_MAX];
} ancfWire;

typedef struct ancfElem {
    int wire, nodeA;       /* global node index of the first node */
    double l, s0, lambda0; /* reference length, arc coordinate of node A, stress-free stretch */
    double EA, EI, rhoA, alpha, beta;
} ancfElem;

/* A material point resolved to its element: r = S(xi) e. */
typedef struct ancfMatPt {
    int elem;
    double xi;
    double S[4];
} ancfMatPt;

typedef struct ancfSpring {
    ancfSpringDef def;
    ancfMatPt a, b;
    int forced; /* static active set: -1 natural law, 0 slack, 1 taut */
} ancfSpring;

typedef struct ancfGSpring {
    ancfGroundSpringDef def;
    ancfMatPt p;
} ancfGSpring;

typedef struct ancfPMass {
    ancfMatPt p;
    double m;
} ancfPMass;

typedef struct ancfPForce {
    ancfMatPt p;
    double fx, fz;
} ancfPForce;

struct ancfMesh {
    int finalized;
    double g;
    ancfLogFn log;
    void *logUser;

    int nNodes, capNodes;
    double *q, *v;
    int *fix; /* ANCF_FIX_* mask per node */
    int nWires, capWires;
    ancfWire *wires;
    int nElems, capElems;
    ancfElem *elems;
    int nSprings, capSprings;
    ancfSpring *springs;
    int nGs, capGs;
    ancfGSpring *gs;
    int nPm, capPm;
    ancfPMass *pm;
    int nPf, capPf;
    ancfPForce *pf;

    /* after ancfMeshFinalize */
    int nFree;
    int *dof;     /* 4*nNodes: free index or -1 */
    int *coordOf; /* nFree: the coordinate of each free index */
    cholmod_common cc;
    int ccStarted;
    cholmod_sparse *A;     /* work matrix: pattern fixed, values per use */
    cholmod_factor *L;     /* symbolic analysis of A's pattern (numeric for statics) */
    cholmod_dense *B;      /* solve workspace (nFree) */
    int *elemMap;          /* 64 per element: slot in A->x or -1 */
    int *springMap;        /* 256 per spring (16 coordinates) */
    int *gsMap, *pmMap;    /* 64 each */
    double *Mx;            /* mass matrix values (wires, point and spring masses) */
    double *MAx;           /* sum of alpha_e M_e (Rayleigh mass part) */
    double *fwork, *rwork; /* 4*nNodes and nFree scratch */
    int bandKD;            /* half-bandwidth of A in the band numbering (pattern.c), or 0 when
                              the free coordinates follow a fill-reducing order instead */
};

/* mesh.c */
/* pattern.c: frees what ancfMeshFinalize made (CHOLMOD objects, maps, workspaces); the mesh
 * is then as before finalising. */
void ancf_release_final(ancfMesh *m);
/* ANCF_OK when m is a finalised mesh; else EINVAL (NULL) or ESTATE (not finalised) with a
 * message naming the function fn. */
ancfStatus ancf_check_ready(const ancfMesh *m, const char *fn, char *err, size_t errSize);
/* Resolves (wire, s) to an element and xi; EINVAL with a message naming what when invalid. */
ancfStatus ancf_resolve(const ancfMesh *m, ancfPoint p, ancfMatPt *mp, const char *what, char *err,
                        size_t errSize);
/* Describes coordinate c (0..4*nNodes-1) as "node k (x) of wire 'name'" into buf. */
void ancf_coord_name(const ancfMesh *m, int c, char *buf, size_t n);
/* r = S e and its velocity at a resolved point for state arrays q, v (either may be NULL). */
void ancf_point_eval(const ancfMesh *m, const ancfMatPt *mp, const double *q, const double *v,
                     double r[2], double vel[2]);
/* Adds the force (fx, fz) at mp to the full-length vector f through S^T. */
void ancf_point_add(const ancfMesh *m, const ancfMatPt *mp, double fx, double fz, double *f);

/* assemble.c */
typedef struct ancfSpringEval {
    double d, ddot, f; /* length, its rate, force (positive in tension) */
    int taut;          /* 1 when the spring carries force */
} ancfSpringEval;
void ancf_spring_eval(const ancfMesh *m, const ancfSpring *sp, const double *q, const double *v,
                      ancfSpringEval *out);
/* Force balance f = external - internal on all coordinates (4*nNodes):
 * loadScale * (gravity + point forces + ground preloads) + extra loads - elastic - damping
 * - springs.  damping = 0 leaves out every velocity term.  When xm is not NULL, also
 * ym = M xm (full mass matrix, all coordinates) in the same pass.  Returns the first
 * element index with a non-finite force, or -1. */
int ancf_force(const ancfMesh *m, const double *q, const double *v, double loadScale,
               const ancfPointLoad *loads, int nloads, int damping, double *f, const double *xm,
               double *ym);
/* A->x = cM M + cK K_t(q) + cC C(q), the damping C = sum alpha M_e + beta K_e + spring and
 * ground dampers (the Rayleigh K_t is the full tangent including the tension part). */
void ancf_assemble(ancfMesh *m, const double *q, const double *v, double cM, double cK, double cC,
                   double *Ax);
/* The roundoff floor of the residual [N]: 4 max(EA/l) eps max|r| (positions far from the
 * origin cannot be resolved finer than their ulp, which the stiff axial springs turn into
 * force).  Solvers never ask for a residual below it. */
double ancf_residual_floor(const ancfMesh *m);
/* y = A x for the symmetric upper-stored values Ax (free coordinates). */
void ancf_symv(const ancfMesh *m, const double *Ax, const double *x, double *y);
/* Relative pivot threshold: a pivot below this fraction of its own diagonal entry means a
 * (numerically) singular matrix, e.g. an unsupported wire (rigid-body mode).  Legitimate
 * pivots of a long supported wire stay above ~1e-10 of their diagonal (a cantilever of 1000
 * elements has ~(1/1000)^3/4 in bending), rigid-body modes come out at roundoff level. */
#define ANCF_PIVOT_TOL 1e-13
/* The message of a failed pivot test at free coordinate freeIndex (with the pivot and the
 * diagonal when withSize). */
void ancf_pivot_error(const ancfMesh *m, int freeIndex, int withSize, double piv, double diag,
                      const char *who, char *err, size_t errSize);
/* Numeric factorisation of the values Ax into L, with a relative pivot test; on failure
 * ESINGULAR and a message naming the coordinate. */
ancfStatus ancf_factor(ancfMesh *m, cholmod_factor *L, const double *Ax, const char *who, char *err,
                       size_t errSize);
/* Solves A x = b with the factor L of A (nFree entries) using the mesh's workspace; x may
 * alias b. */
ancfStatus ancf_solve(ancfMesh *m, cholmod_factor *L, const double *b, double *x, char *err,
                      size_t errSize);
/* band.c: a banded copy of an LDL^T factor for fast triangular solves (when m->bandKD > 0). */
typedef struct ancfBand {
    int n, kdA, kd, blocks; /* unknowns, A's half-bandwidth, the one used (even, >= 4),
                               blocks of 4 rows */
    double *F, *B;          /* per block, 4 x (4 + kd): the forward and backward sweep's matrix */
    double *w;              /* the solve's work vector */
    double *LB;             /* the factor as a dense band: L[j + i, j] at [j (kdA + 1) + i],
                               D_j at i = 0 */
} ancfBand;
/* Sizes b for mesh m (nothing when m->bandKD is 0: ancf_band_factor and solve are not used);
 * ENOMEM (nothing kept) on failure. */
ancfStatus ancf_band_init(const ancfMesh *m, ancfBand *b);
void ancf_band_free(ancfBand *b);
/* LDL^T factorisation of the values Ax (m->A's pattern) into b, with ancf_factor's checks
 * and messages: ENAN for a non-finite entry, ESINGULAR naming the coordinate of a failed
 * pivot test (who starts the message). */
ancfStatus ancf_band_factor(const ancfMesh *m, const double *Ax, ancfBand *b, const char *who,
                            char *err, size_t errSize);
/* Solves L D L^T x = rhs (n entries; x may alias rhs). */
void ancf_band_solve(const ancfBand *b, const double *rhs, double *x);
/* Index of the largest |entry| of a free vector. */
int ancf_argmax_abs(const double *x, int n);

/* Work of the split force pass (ancf_force_split): per-element outputs (batch-major), the
 * material of each batch, per batch the first node when its elements are consecutive on one
 * wire (else -1) and, per node, the element ending and the one starting at it (-1: none). */
#define ANCF_MAX_THREADS 16
typedef struct ancfSplitWork {
    double *ef, *em; /* 8 per element */
    double *mat;     /* 6 x ANCF_BATCH per batch: l, EA, EI, rhoA, alpha, beta */
    int *firstNode;  /* per batch */
    int *endsAt, *startsAt;
    int batches;         /* ceil(elements / ANCF_BATCH) */
    int threads;         /* threads of the pass, 1 .. ANCF_MAX_THREADS */
    unsigned char *taut; /* per spring: carried force at the last pass (written by it) */
} ancfSplitWork;
/* element_batch.c: F and K_t ve of ANCF_BATCH elements, coordinate-major (entry k of element
 * j at [k * ANCF_BATCH + j]); per-element lengths, stretches lambda0, EA, EI. */
#define ANCF_BATCH 8
void ancf_element_batch(const double *restrict e, const double *restrict ve,
                        const double *restrict len, const double *restrict lambda0,
                        const double *restrict EA, const double *restrict EI, double *restrict F,
                        double *restrict Kv);
/* element_batch.c: the tangent stiffness K_t (8 x 8, ancf_element_eval's) of ANCF_BATCH
 * elements, entry (r, c) of element j at [(8 r + c) * ANCF_BATCH + j]. */
void ancf_tangent_batch(const double *restrict e, const double *restrict len,
                        const double *restrict lambda0, const double *restrict EA,
                        const double *restrict EI, double *restrict K);
/* element_batch.c: y = M_e x of ANCF_BATCH elements, the same layout, for lengths len and
 * masses per length rhoA. */
void ancf_mass_batch(const double *restrict x, const double *restrict len,
                     const double *restrict rhoA, double *restrict y);
/* Sizes w for mesh m and a pass on threads threads; ENOMEM (nothing kept) on failure. */
ancfStatus ancf_split_init(const ancfMesh *m, int threads, ancfSplitWork *w);
void ancf_split_free(ancfSplitWork *w);
/* f = f(q, v) with damping and full loads (as ancf_force(m, q, v, 1, NULL, 0, 1, ...)) and
 * ma = M a, all coordinates, in a fixed order; returns the first element with a non-finite force,
 * or -1. */
int ancf_force_split(const ancfMesh *m, const ancfSplitWork *w, const double *q, const double *v,
                     const double *a, double *f, double *ma);

#endif
