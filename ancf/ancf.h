/* ancf.h - planar ANCF wire library: mesh, discrete elements, solvers.
 *
 * The front door of ancf/.  No ODE, no file I/O, no printing.  Every function that can fail
 * returns an ancfStatus and ends with (char *err, size_t errSize): a caller-owned buffer
 * (may be NULL) that receives one line saying what failed and where (function or
 * TypeName.field, element, node, spring, time).  ANCF_ERR_MAX is the recommended size.
 * Numerical trouble that is not an error is a counted warning (ancfWarning), never printed.
 *
 * Frame and units: the wires live in the x-z plane of the world frame (x along the track,
 * z up, gravity along -z).  SI units everywhere: m, kg, s, N.
 *
 * Coordinates.  Each node carries four generalised coordinates q = [x, z, dx/ds, dz/ds]:
 * its position and the slope of the wire with respect to the element's reference arc
 * coordinate s.  A wire is an ordered chain of nodes and elements; its arc coordinate s runs
 * from 0 at its first node and adds up the reference lengths (those of the positions given
 * at creation; the stress-free length of each element is separate, see ancfWireDef).
 * Everything that attaches to a wire (springs, masses, forces, a pantograph contact) names a
 * material point (wire, s).  The element functions are in ancf_element.h (internal).
 *
 * Typical use:
 *     ancfMesh *m;  int w;
 *     ancfMeshCreate(&m, err, sizeof err);
 *     ancfMeshAddWire(m, &wireDef, &w, err, sizeof err);           // nodes + elements
 *     ancfMeshFixNode(m, ancfWireNode(m, w, 0), ANCF_FIX_POSITION, err, sizeof err);
 *     ancfMeshAddSpring(m, &springDef, NULL, err, sizeof err);     // droppers, ...
 *     ancfMeshFinalize(m, err, sizeof err);                        // sparse pattern
 *     ancfStaticDef sd = ancfDefaultStaticDef();
 *     ancfStaticSolve(m, &sd, &staticReport, err, sizeof err);     // equilibrium
 *     ancfDynamicsDef dd = ancfDefaultDynamicsDef();  ancfDynamics *d;
 *     ancfDynamicsCreate(m, &dd, &d, err, sizeof err);             // borrows m
 *     ancfDynamicsStep(d, loads, nloads, &stepReport, err, sizeof err); // one step h
 *     ancfDynamicsDestroy(d);  ancfMeshDestroy(m);
 * (each call returns ANCF_OK or a status to check). */
#ifndef ANCF_H
#define ANCF_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ANCF_ERR_MAX 256 /* recommended size of the caller's error buffer */

/* Status of a fallible call; the values are those of every railode module. */
typedef enum ancfStatus {
    ANCF_OK = 0,
    ANCF_EINVAL = 1,    /* an invalid definition, argument or input value (the message names it) */
    ANCF_ESTATE = 2,    /* a call out of order (e.g. adding to a finalised mesh) */
    ANCF_ENOMEM = 3,    /* allocation failed */
    ANCF_ENOCONV = 6,   /* a Newton solve did not converge in its allowed iterations */
    ANCF_ESINGULAR = 7, /* the system matrix is singular or not positive definite */
    ANCF_ENAN = 8       /* a NaN or infinity appeared in the state or the residual */
} ancfStatus;

/* The enum's name as text, e.g. "ANCF_ENOCONV". */
const char *ancfStatusName(ancfStatus s);

/* Numerical trouble that is not an error: the call succeeded, its result is within the
 * tolerances it was given, but the solver had to work harder or accept on a weaker test
 * than usual.  A report carries the bit mask (1u << w) of what the call raised. */
typedef enum ancfWarning {
    /* ancfDynamicsStep: the step needed more Newton corrections than slowIterations (the
     * threshold at which ANCF_REFACTOR_WHEN_SLOW renews its factor), e.g. a sudden load or
     * a slack/taut switch of a dropper that the predictor did not see coming */
    ANCF_WARN_NEWTON_SLOW = 0,
    /* ancfDynamicsStep: the step was accepted only because the last correction fell below
     * tolStep while the residual was still above both residual tests (tolResidual and
     * tolLoadFraction of the load scale): Newton stagnated (ill conditioning or roundoff) */
    ANCF_WARN_NEWTON_STAGNATED = 1,
    /* ancfStaticSolve: the set of slack tension-only springs changed after the first solve,
     * so the solve was repeated at full load from the previous solution (without load
     * stepping); the result is an equilibrium, but not necessarily the one the load path
     * from the start state reaches */
    ANCF_WARN_ACTIVE_SET = 2,
    ANCF_WARN_COUNT
} ancfWarning;

/* The enum's name as text, e.g. "ANCF_WARN_NEWTON_SLOW". */
const char *ancfWarningName(ancfWarning w);

/* Optional log sink for progress lines of the solvers (NULL: silent, the default). */
typedef void (*ancfLogFn)(void *user, const char *line);

typedef struct ancfMesh ancfMesh;
typedef struct ancfDynamics ancfDynamics;

/* ---------------------------------------------------------------------------------------
 * Mesh definitions */

/* Material of a wire (a plain value inside ancfWireDef). */
typedef struct ancfMaterial {
    double EA;    /* axial stiffness E*A [N], (0, inf); 17.7e6 (118 GPa x 150 mm^2) [2] */
    double EI;    /* bending stiffness E*I [N m^2], [0, inf); 195 [1] */
    double rhoA;  /* mass per length [kg/m], (0, inf); 1.35 [2] */
    double alpha; /* Rayleigh damping, mass-proportional part [1/s], [0, inf); 0.0125 [choice] */
    double beta;  /* Rayleigh damping, stiffness-proportional part [s], [0, inf); 1e-4 [choice] */
} ancfMaterial;

/* One wire: a chain of nodeCount nodes.  Defaults: the EN 50318 contact wire (en50318.md). */
typedef struct ancfWireDef {
    int nodeCount;         /* number of nodes, [2, inf); elements = nodeCount - 1; 0: must be
                              set */
    const double *x;       /* nodeCount initial x positions [m], finite; NULL: must be set */
    const double *z;       /* nodeCount initial z positions [m], finite; NULL: must be set;
                              neighbouring nodes at least 1e-9 m apart */
    const double *slopeX;  /* nodeCount initial slopes dx/ds, finite, or NULL (default):
                              from the polyline */
    const double *slopeZ;  /* nodeCount initial slopes dz/ds, or NULL (default): from the
                              polyline; when both are given each (dx/ds, dz/ds) must be
                              nonzero */
    ancfMaterial material; /* see ancfMaterial */
    /* Stress-free length of each element as a multiple of its reference length, nodeCount-1
     * entries, each (0, 1.5]; NULL (default) = all equal to lambda0.  Pre-tension T in a
     * straight element: lambda0 = 1 / (1 + T/EA). */
    const double *elementLambda0;
    double lambda0;   /* used when elementLambda0 is NULL, (0, 1.5]; 1 [choice] */
    const char *name; /* for messages (copied), may be NULL (default) */
    int cookie;       /* set by ancfDefaultWireDef; do not change */
} ancfWireDef;

ancfWireDef ancfDefaultWireDef(void);

/* Which coordinates of a node to fix (bit mask of ANCF_FIX_X .. ANCF_FIX_DZ). */
enum {
    ANCF_FIX_X = 1,
    ANCF_FIX_Z = 2,
    ANCF_FIX_DX = 4,
    ANCF_FIX_DZ = 8,
    ANCF_FIX_POSITION = 3,
    ANCF_FIX_ALL = 15
};

/* Law of a two-point spring. */
typedef enum ancfSpringLaw {
    ANCF_SPRING_LINEAR = 0,      /* pushes and pulls */
    ANCF_SPRING_TENSION_ONLY = 1 /* no force when shorter than its free length (dropper) */
} ancfSpringLaw;

/* A material point: arc coordinate s [m] on a wire. */
typedef struct ancfPoint {
    int wire;
    double s;
} ancfPoint;

/* Spring between two material points (a dropper, a registration link).  Force along the
 * current line between them: f = k (d - freeLength) + c d', zero for a slack tension-only
 * spring (d <= freeLength) and for a taut one whose damper would make f negative.
 * Defaults: an EN 50318 dropper. */
typedef struct ancfSpringDef {
    ancfPoint a, b;    /* end points, inside their wires; wire -1: must be set */
    double k;          /* stiffness [N/m], (0, inf); 1e5 [2] */
    double c;          /* damping along the line [N s/m], [0, inf); 0 [choice] */
    double freeLength; /* [m], [0, inf); 0; form finding may reset it
                          (ancfMeshSetSpringFreeLength) */
    double mass;       /* total mass [kg], [0, inf), lumped half at each end; 0 [choice] */
    ancfSpringLaw law; /* ANCF_SPRING_TENSION_ONLY [2] (a dropper buckles) */
    int cookie;        /* set by ancfDefaultSpringDef; do not change */
} ancfSpringDef;

ancfSpringDef ancfDefaultSpringDef(void);

/* Spring from a material point to ground (steady arm, messenger support, elastic fixing):
 * f = preload - K (r - anchor) - C v, with K = diag(kx, kz), C = diag(cx, cz).  Every
 * value finite; defaults zero [choice]. */
typedef struct ancfGroundSpringDef {
    ancfPoint p;               /* the point, inside its wire; wire -1: must be set */
    double anchorX, anchorZ;   /* rest position [m]; 0 */
    double kx, kz;             /* stiffness [N/m], [0, inf); 0 */
    double cx, cz;             /* damping [N s/m], [0, inf); 0 */
    double preloadX, preloadZ; /* constant force at the rest position [N]; 0 */
    int cookie;                /* set by ancfDefaultGroundSpringDef; do not change */
} ancfGroundSpringDef;

ancfGroundSpringDef ancfDefaultGroundSpringDef(void);

/* ---------------------------------------------------------------------------------------
 * Mesh life cycle.  Add wires, fixings and discrete elements, then finalise once; after
 * that only values may change (free lengths, preloads, forces, pre-strain), not the
 * structure.  Adding after ancfMeshFinalize is ANCF_ESTATE. */

/* Creates an empty mesh (gravity 9.81 m/s^2).  On failure *out is NULL (ANCF_ENOMEM). */
ancfStatus ancfMeshCreate(ancfMesh **out, char *err, size_t errSize);
/* Frees the mesh; NULL is a no-op.  Destroy every ancfDynamics made on it first. */
void ancfMeshDestroy(ancfMesh *m);
/* Sets the progress-line sink of the solvers (fn NULL: silent).  Borrowed: user must stay
 * valid while the mesh may call fn (until it is reset or the mesh destroyed). */
void ancfMeshSetLog(ancfMesh *m, ancfLogFn fn, void *user);
/* Gravity [m/s^2] along -z, finite; default 9.81. */
ancfStatus ancfMeshSetGravity(ancfMesh *m, double g, char *err, size_t errSize);

/* Adds a wire; *index (may be NULL) receives its index (-1 on failure).  The def and its
 * arrays are read during the call only (copied).  EINVAL names the wire and the field
 * (ancfWireDef.x[k], ancfWireDef.material.EA, ...) or the element. */
ancfStatus ancfMeshAddWire(ancfMesh *m, const ancfWireDef *def, int *index, char *err,
                           size_t errSize);
/* Accessors by index: -1 (int) or NaN (double) when the wire or k is out of range. */
int ancfWireNode(const ancfMesh *m, int wire, int k);     /* global node index of node k */
int ancfWireNodeCount(const ancfMesh *m, int wire);       /* nodes of the wire */
double ancfWireLength(const ancfMesh *m, int wire);       /* reference length [m] */
double ancfWireNodeS(const ancfMesh *m, int wire, int k); /* arc coordinate of node k [m] */

/* Fixes the coordinates mask (ANCF_FIX_*) of a node (global index). */
ancfStatus ancfMeshFixNode(ancfMesh *m, int node, int mask, char *err, size_t errSize);
/* Discrete elements; *index (may be NULL) receives the new element's index (-1 on
 * failure).  EINVAL names the element and the field (ancfSpringDef.k, ...). */
ancfStatus ancfMeshAddSpring(ancfMesh *m, const ancfSpringDef *def, int *index, char *err,
                             size_t errSize);
ancfStatus ancfMeshAddGroundSpring(ancfMesh *m, const ancfGroundSpringDef *def, int *index,
                                   char *err, size_t errSize);
/* A point mass [kg], [0, inf), at a material point. */
ancfStatus ancfMeshAddPointMass(ancfMesh *m, ancfPoint p, double mass, int *index, char *err,
                                size_t errSize);
/* A constant force [N] at a material point, part of the static and dynamic load. */
ancfStatus ancfMeshAddPointForce(ancfMesh *m, ancfPoint p, double fx, double fz, int *index,
                                 char *err, size_t errSize);

/* Builds the sparse pattern and its symbolic factorisation.  EINVAL: no wire, or every
 * coordinate fixed. */
ancfStatus ancfMeshFinalize(ancfMesh *m, char *err, size_t errSize);

/* Values that may change after finalising (finite; EINVAL names the item). */
ancfStatus ancfMeshSetSpringFreeLength(ancfMesh *m, int spring, double freeLength, char *err,
                                       size_t errSize);
ancfStatus ancfMeshSetGroundSpringPreload(ancfMesh *m, int gs, double fx, double fz, char *err,
                                          size_t errSize);
ancfStatus ancfMeshSetGroundSpringAnchor(ancfMesh *m, int gs, double x, double z, char *err,
                                         size_t errSize);
ancfStatus ancfMeshSetPointForce(ancfMesh *m, int pf, double fx, double fz, char *err,
                                 size_t errSize);
/* Stress-free stretch of one element, (0, 1.5]. */
ancfStatus ancfMeshSetElementLambda0(ancfMesh *m, int wire, int element, double lambda0, char *err,
                                     size_t errSize);

/* Sizes (0 for a NULL mesh). */
int ancfMeshNodeCount(const ancfMesh *m);
int ancfMeshElementCount(const ancfMesh *m);
int ancfMeshDofCount(const ancfMesh *m); /* free (unfixed) coordinates */
int ancfMeshSpringCount(const ancfMesh *m);

/* State: q and v are 4*nodeCount entries (all coordinates, fixed ones included; node k's
 * entries at 4k .. 4k+3 = x, z, dx/ds, dz/ds).  Either pointer may be NULL to skip (Get) or
 * keep (Set) that part.  SetState refuses non-finite values (ANCF_EINVAL, naming the node). */
void ancfMeshGetState(const ancfMesh *m, double *q, double *v);
ancfStatus ancfMeshSetState(ancfMesh *m, const double *q, const double *v, char *err,
                            size_t errSize);

/* Position r, slope t = dr/ds and velocity v at a material point of the current state; any
 * output may be NULL.  EINVAL when the wire or s is out of range. */
ancfStatus ancfWireEval(const ancfMesh *m, ancfPoint p, double r[2], double t[2], double v[2],
                        char *err, size_t errSize);
/* Arc coordinate *s where the wire's current x equals x (for nearly horizontal wires: the
 * contact point under a pantograph at x).  EINVAL when x is outside the wire. */
ancfStatus ancfWireLocateX(const ancfMesh *m, int wire, double x, double *s, char *err,
                           size_t errSize);
/* Current length [m] and force [N] (positive in tension) of a spring; NaN when out of range. */
void ancfSpringState(const ancfMesh *m, int spring, double *length, double *force);
/* Force [N] a ground spring puts on the wire now (x, z); NaN when out of range. */
void ancfGroundSpringForce(const ancfMesh *m, int gs, double f[2]);

/* Energies [J] of the current state: kinetic (wires, point and spring masses), elastic
 * (wires), springs (two-point and ground, preload work included), gravity potential (zero
 * at z = 0).  The work of point forces and step loads is not included.  Any may be NULL. */
void ancfMeshEnergy(const ancfMesh *m, double *kinetic, double *elastic, double *springs,
                    double *gravity);

/* A point load for one solve or step: force [N] at a material point. */
typedef struct ancfPointLoad {
    ancfPoint p;
    double fx, fz;
} ancfPointLoad;

/* ---------------------------------------------------------------------------------------
 * Static solver: Newton-Raphson with load stepping on gravity and constant loads, and an
 * active set for the tension-only springs. */
typedef struct ancfStaticDef {
    int loadSteps;              /* equal load increments, [1, 10000]; 1 [choice] */
    int maxIterations;          /* Newton iterations per load step, [1, 1000]; 50 [choice] */
    double tolResidual;         /* converged when |residual|_inf < tolResidual [N], (0, inf); 1e-6
                                   [choice]; the roundoff floor is used when larger (static.c) */
    double tolStep;             /* ... and |dq|_inf < tolStep [m], (0, inf); 1e-10 [choice] */
    int maxActiveSetSweeps;     /* solves while the set of slack springs changes, [1, 1000]; 20
                                   [choice] */
    const ancfPointLoad *loads; /* extra point loads during the solve (read during the call
                                   only), NULL (default) when loadCount is 0 */
    int loadCount;              /* entries of loads, [0, inf); 0 */
    int cookie;                 /* set by ancfDefaultStaticDef; do not change */
} ancfStaticDef;

ancfStaticDef ancfDefaultStaticDef(void);

typedef struct ancfStaticReport {
    int iterations; /* total Newton iterations */
    int loadSteps;  /* load steps used */
    int activeSetSweeps;
    double residual;   /* final |residual|_inf [N] */
    int slackSprings;  /* tension-only springs slack at the solution */
    unsigned warnings; /* bit mask (1u << ancfWarning) raised by this solve */
} ancfStaticReport;

/* Solves for the static equilibrium from the mesh's current q (gravity, point forces,
 * preloads, def->loads); on success the mesh holds the solution with v = 0, on failure it
 * keeps its state.  rep (may be NULL) is filled in both cases.  ESTATE before
 * ancfMeshFinalize; ENOCONV, ESINGULAR, ENAN name the load scale and the coordinate. */
ancfStatus ancfStaticSolve(ancfMesh *m, const ancfStaticDef *def, ancfStaticReport *rep, char *err,
                           size_t errSize);

/* ---------------------------------------------------------------------------------------
 * Modal analysis about the current state: the lowest natural frequencies of the linearised
 * undamped system K phi = omega^2 M phi on the free coordinates (slack tension-only
 * springs carry no stiffness).  freqs [Hz] ascending, count entries, count in [1, free
 * coordinates]; modes (may be NULL): count vectors of 4*nodeCount entries (fixed
 * coordinates zero), mass-normalised.  ESINGULAR for an unsupported mesh. */
ancfStatus ancfModalAnalysis(ancfMesh *m, int count, double *freqs, double *modes, char *err,
                             size_t errSize);

/* ---------------------------------------------------------------------------------------
 * Dynamics: generalised-alpha (Chung & Hulbert 1993) with Newton iterations on the sparse
 * symmetric effective matrix (CHOLMOD).  rhoInf = 1 is the undamped trapezoidal rule;
 * lower values damp the high frequencies.  Two schemes solve these equations
 * (ancfDynamicsDef.scheme): the reference Newton, and a fast modified Newton that needs no
 * force at the accepted state.  Method, convergence tests and measured figures: dynamics.c. */
typedef enum ancfRefactor {
    ANCF_REFACTOR_EVERY_ITERATION = 0, /* full Newton */
    ANCF_REFACTOR_EVERY_STEP = 1,      /* modified Newton within the step */
    ANCF_REFACTOR_WHEN_SLOW = 2        /* keep the factor across steps; renew when Newton slows */
} ancfRefactor;

/* The step's scheme.  Both solve the same generalised-alpha equations; they differ in how
 * a step is accepted and what it evaluates (dynamics.c). */
typedef enum ancfScheme {
    /* the reference: Newton until the residual tests hold; the force at the accepted state
     * is evaluated (it feeds the next step's alpha_f blend and the residual test) */
    ANCF_SCHEME_NEWTON = 0,
    /* the fast scheme: modified Newton accepted when a correction is below tolCorrection,
     * without a force evaluation at the accepted state (the next step's alpha_f term takes
     * the force the balance implies); element forces in vectorised batches */
    ANCF_SCHEME_MODIFIED_NEWTON = 1
} ancfScheme;

typedef struct ancfDynamicsDef {
    double h;              /* time step [s], (0, 1]; 1e-3 [choice] (0.1-1 ms in the literature) */
    double rhoInf;         /* spectral radius at infinite frequency, [0, 1]; 0.9 [choice] */
    int maxIterations;     /* Newton iterations per step, [1, 1000]; 20 [choice] */
    double tolResidual;    /* converged when |residual|_inf < tolResidual [N], (0, inf); 1e-6
                              [choice]; the roundoff floor is used when larger */
    double tolStep;        /* ... or the last correction |dq|_inf < tolStep [m], (0, inf);
                              1e-10 [choice] */
    ancfRefactor refactor; /* factorisation reuse; ANCF_REFACTOR_WHEN_SLOW [choice] */
    int slowIterations;    /* WHEN_SLOW renews the factor when a step needed this many
                              corrections, or when a correction other than the step's first
                              made the residual grow; [1, 1000]; 4 [choice]; a step with more
                              raises ANCF_WARN_NEWTON_SLOW (every policy) */
    /* The scaled test: a step is also converged when the last correction is below
     * tolDisplacement AND the residual below tolLoadFraction times the step's largest nodal
     * load (0 switches the test off).  Defaults from a convergence study on EN 50318
     * (dynamics.c) [choice]. */
    double tolDisplacement; /* [m], [0, inf); 2e-6 */
    double tolLoadFraction; /* [-], (0, 1]; 1e-3 */
    ancfScheme scheme;      /* ANCF_SCHEME_NEWTON (the reference) [choice] */
    /* ANCF_SCHEME_MODIFIED_NEWTON only: a step is accepted after the first correction
     * |dq|_inf below tolCorrection [m], (0, inf); 1e-5 [choice] from the accuracy study of
     * dynamics.c: over the 8640-step EN 50318 run the contact wire under the load and at
     * the supports stays within 1.4e-6 m of the tight reference (target 2e-6 m); tolStep and
     * ANCF_WARN_NEWTON_STAGNATED do not apply to this scheme */
    double tolCorrection;
    /* ANCF_SCHEME_MODIFIED_NEWTON only: threads sharing the element phase of the force pass,
     * [1, 16]; 1 [choice] (the triangular solves do not split; measured gain and cost on a
     * shared machine in dynamics.c).  Any count gives the same bits as 1 (a fixed partition,
     * per-element outputs summed in a fixed order); without OpenMP in the build the pass
     * runs on one thread. */
    int threads;
    /* Point loads acting in the start state (read at creation only): the initial
     * accelerations solve M a0 = f(q0, v0) + these loads, so that a mesh in static
     * equilibrium under loads (ancfStaticSolve with them) starts at rest when its first
     * steps carry the same loads; NULL (default) when startLoadCount is 0 */
    const ancfPointLoad *startLoads;
    int startLoadCount; /* entries of startLoads, [0, inf); 0 */
    int cookie;         /* set by ancfDefaultDynamicsDef; do not change */
} ancfDynamicsDef;

ancfDynamicsDef ancfDefaultDynamicsDef(void);
/* Checks a definition alone (no mesh needed: the start loads' points are checked by
 * ancfDynamicsCreate); ANCF_EINVAL names the first bad field. */
ancfStatus ancfDynamicsDefValidate(const ancfDynamicsDef *def, char *err, size_t errSize);

typedef struct ancfStepReport {
    int iterations;     /* Newton corrections of this step */
    int factorizations; /* numeric factorisations done in this step */
    double residual;    /* final |residual|_inf [N]; in the fast scheme, a step accepted on
                           tolCorrection reports the residual before its last correction */
    double tolerance;   /* residual tolerance applied [N]: max(tolResidual, roundoff floor) */
    unsigned warnings;  /* bit mask (1u << ancfWarning) raised by this step */
} ancfStepReport;

/* Creates an integrator that starts from the mesh's current state (q, v; accelerations
 * from M a = f) with the definition def (not NULL, from ancfDefaultDynamicsDef).
 * Borrowed: the mesh (finalised, ESTATE otherwise) must outlive the dynamics object; every
 * accepted step writes the mesh's state (q, v), and the factor lives in the mesh's CHOLMOD
 * workspace.  The other values of the mesh may change between steps (ancfMeshSet*); a
 * state set with ancfMeshSetState restarts the integration from it.  On failure *out is
 * NULL. */
ancfStatus ancfDynamicsCreate(ancfMesh *mesh, const ancfDynamicsDef *def, ancfDynamics **out,
                              char *err, size_t errSize);
/* Frees the integrator (not the mesh); NULL is a no-op. */
void ancfDynamicsDestroy(ancfDynamics *d);
/* Advances the mesh by one step h under the loads (held over the step; loadCount >= 0), in
 * addition to gravity and the mesh's point forces.  rep (may be NULL) is filled in every
 * case.  On failure the mesh keeps the state of the start of the step and err says when
 * (time) and where. */
ancfStatus ancfDynamicsStep(ancfDynamics *d, const ancfPointLoad *loads, int loadCount,
                            ancfStepReport *rep, char *err, size_t errSize);
/* Time [s] of the last accepted step (0 at creation). */
double ancfDynamicsTime(const ancfDynamics *d);
/* Totals since creation: accepted steps, Newton iterations and numeric factorisations
 * (those of failed steps included).  Any output may be NULL. */
void ancfDynamicsCounters(const ancfDynamics *d, long *steps, long *iterations,
                          long *factorizations);
/* How many accepted steps raised the warning w since creation (-1 for a NULL d or a w out
 * of range). */
long ancfDynamicsWarningCount(const ancfDynamics *d, ancfWarning w);

#ifdef __cplusplus
}
#endif
#endif
