/* ro_internal.h - helpers shared by the files of plugin/ (not installed). */
#ifndef RO_INTERNAL_H
#define RO_INTERNAL_H

#include <stddef.h>

#include "railode.h"

/* Writes a printf-style message of at most errSize - 1 characters into err (nothing when err
 * is NULL or errSize is 0).  The one way a plugin function fills the caller's buffer. */
void ro_set_error(char *err, size_t errSize, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
/* Cookies of the plugin's definitions (CONTRIBUTING.md). */
#define RO_COOKIE_PANTOGRAPH 0x524f5041 /* "ROPA" */
#define RO_COOKIE_STEPPER 0x524f5354    /* "ROST" */
#define RO_COOKIE_WHEELSET 0x524f5753   /* "ROWS" */
#define RO_COOKIE_SUSPENSION 0x524f5355 /* "ROSU" */
#define RO_COOKIE_VEHICLE 0x524f5645    /* "ROVE" */

/* RO_OK when v is finite and inside lo..hi (each end open or closed), else RO_EINVAL with
 * "fn: name = v is out of range, expected [lo, hi]" or "fn: name = v is not a finite
 * number" (without "fn: " when fn is NULL, for a definition's field "TypeName.field"). */
roStatus ro_check_range(const char *fn, const char *name, double v, double lo, int loOpen,
                        double hi, int hiOpen, char *err, size_t errSize);

/* ---------------------------------------------------------------------------------------
 * Force producers: everything that puts forces on ODE bodies (a pantograph's springs and
 * contact; later the suspension and the wheel-rail contact) has these two calls, which the
 * stepper makes in a fixed order around each ODE sub-step starting at time t [s] of length
 * h [s].  before() adds forces and may create contact joints in the stepper's joint group;
 * after() reads what the step did (joint feedback). */
typedef struct ro_producer {
    roStatus (*before)(void *self, roStepper *st, double t, double h, char *err, size_t errSize);
    /* may be NULL */
    roStatus (*after)(void *self, roStepper *st, double t, double h, char *err, size_t errSize);
    /* may be NULL: checks the producer's bodies (and, when forces is 1, the forces added to
     * them) are finite before and after each dWorldStep; RO_ENAN with "t = ... s: <body>: ..."
     * (ODE aborts on a NaN, so the check must come before dWorldStep) */
    roStatus (*check)(void *self, double t, int forces, char *err, size_t errSize);
    /* may be NULL: frees self; the stepper owns what it steps and calls it in
     * roStepperDestroy (the last producer first) */
    void (*destroy)(void *self);
    void *self;
    /* what it is, for the split of the coupling's wall time (roStepperProducerTimings) */
    int kind;
} ro_producer;

/* ro_producer.kind */
enum {
    RO_PRODUCER_OTHER = 0,
    RO_PRODUCER_PANTOGRAPH,
    RO_PRODUCER_WHEEL_RAIL,
    RO_PRODUCER_SUSPENSION,
    RO_PRODUCER_KINDS
};

#define RO_MAX_PRODUCERS 64

/* Adds a force producer at the end of the stepper's fixed order (the order of the calls).
 * ESTATE once started, EINVAL when full: then the caller still owns pr.self. */
roStatus ro_stepper_add_producer(roStepper *st, ro_producer pr, char *err, size_t errSize);

#define RO_MAX_PANTOGRAPHS 16

struct roPantograph {
    roPantographDef def;
    char name[64];
    int index;                              /* in its stepper */
    dBodyID body[RO_PANTOGRAPH_MAX_LEVELS]; /* level bodies, 0 = head */
    dBodyID carrier;                        /* RO_BASE_CARRIER: the kinematic carrier */
    dJointID slider[RO_PANTOGRAPH_MAX_LEVELS];
    dJointID motor;          /* RO_CONTACT_BILATERAL: the z row */
    dJointFeedback feedback; /* of the contact joint or the motor */
    double erp, cfm;         /* the joints' softness from k, c at the stepper's ODE step */
    double staticForce;      /* F0 [N] */
    double gap[RO_PANTOGRAPH_MAX_LEVELS];     /* static distance level i -> level i+1 / base [m] */
    double preload[RO_PANTOGRAPH_MAX_LEVELS]; /* static force of spring i [N], pushing i up */
    /* the contact of the current sub-step */
    int jointActive;  /* a contact joint or the motor acts in this sub-step */
    int onWire;       /* the head is under the wire in this sub-step */
    ancfPoint point;  /* wire point under the head */
    double subForce;  /* force on the wire in this sub-step [N], upward */
    double normal[3]; /* direction of the contact force on the head in this sub-step */
    /* accumulated over the current macro step */
    double macroImpulse; /* [N s] */
    int macroContacts;
    unsigned macroWarnings;
    roPantographState state;
};

struct roStepper {
    roStepperDef def;
    dWorldID world;
    dJointGroupID contacts; /* the contact joints of one sub-step */
    ancfCatenary *cat;      /* borrowed, may be NULL */
    ancfMesh *mesh;         /* the catenary's mesh */
    int contactWire;        /* its wire index, -1 without a catenary */
    ancfDynamics *dyn;
    roRigidWireFn rigidWire; /* a rigid wire instead of the catenary, or NULL */
    void *rigidUser;
    double H, h;      /* macro step, ODE sub-step [s] */
    double time;      /* of the last macro step [s] */
    double waveSpeed; /* the contact wire's sqrt(T / rhoA) [m/s], NaN without one */
    double stepStart; /* t_n of the macro step under way */
    int started, broken;
    roPantograph *panto[RO_MAX_PANTOGRAPHS];
    int pantoCount;
    ro_producer producers[RO_MAX_PRODUCERS];
    int producerCount;
    ancfPointLoad *loads; /* the wire loads of one macro step */
    int loadCount, loadCapacity;
    long warningCount[RO_WARN_COUNT];
    double timeCatenary, timeOde, timeCoupling;
    double timeKind[RO_PRODUCER_KINDS]; /* the producers' before and after calls by kind [s] */
};

/* Adds one sub-step's contact force f [N] (upward on the wire) at point p to the macro
 * step's wire loads, weighted h / H so that the load held over the macro step carries the
 * sub-step's impulse.  Returns the load as stored [N]. */
double ro_stepper_add_wire_load(roStepper *st, ancfPoint p, double f);

/* pantograph.c */
roStatus ro_pantograph_create(roStepper *st, const roPantographDef *def, roPantograph **out,
                              char *err, size_t errSize);
void ro_pantograph_destroy(roPantograph *p);
void ro_pantograph_destroy_self(void *self); /* the producer's destroy */
/* The static contact force F0 from the base's speed and the world's gravity now, into
 * p->staticForce; EINVAL when it does not press the head up. */
roStatus ro_pantograph_static_force(roPantograph *p, roStepper *st, char *err, size_t errSize);
/* Seats the pantograph for the start: zUnderside, the wire's underside height under the
 * head (NaN when not under the wire) -> static positions, sliders, preloads, the bilateral
 * motor. */
roStatus ro_pantograph_start(roPantograph *p, roStepper *st, double zUnderside, char *err,
                             size_t errSize);
roStatus ro_pantograph_before(void *self, roStepper *st, double t, double h, char *err,
                              size_t errSize);
roStatus ro_pantograph_after(void *self, roStepper *st, double t, double h, char *err,
                             size_t errSize);
/* Closes the macro step that started at t0: the state's force means and impulses. */
void ro_pantograph_end_macro(roPantograph *p, double t, double H);
/* The head's track position x [m] now. */
double ro_pantograph_head_x(const roPantograph *p);

#endif
