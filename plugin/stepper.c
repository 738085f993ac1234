/* stepper.c - the co-simulation stepper: ODE sub-steps inside each catenary macro step.
 *
 * One macro step (roStepperStep) from t_n to t_n + H:
 *   for each of the subSteps ODE steps j (h = H / subSteps, t = t_n + j h):
 *       every force producer's before(t, h), in the order they were added
 *       dWorldStep(h)                        (ODE's exact LCP stepper, deterministic)
 *       every producer's after(t, h)         (joint feedback -> wire loads)
 *   the catenary's implicit step H under the wire loads of all sub-steps, each at the wire
 *   point where its sub-step's force acted, weighted h / H (the impulse of the macro step
 *   arrives at the places it acted; nothing is lost or counted twice where the head crosses
 *   an element boundary, because each sub-step's load is located on its own)
 * The head sees the wire through the state of t_n (held, or moved on by its velocity, the
 * roWirePrediction): an explicit staggered coupling whose error is measured by the
 * convergence study (halving H and h), not assumed.
 *
 * The start (roStepperStart) puts the catenary in its static state under the pantographs'
 * static contact forces (ancfStaticSolve with those point loads), seats the heads on it and
 * preloads their springs, so the run starts in static equilibrium.
 *
 * Macro step and scheme defaults [choice]: H = 1 ms (en50318.md lessons: results did not
 * move when halved); the fast catenary scheme (ANCF_SCHEME_MODIFIED_NEWTON, issue 9: within
 * 1.4e-6 m of the reference scheme over the EN 50318 run) -- its effect on the statistics is
 * in the convergence table of the pantograph validation (tests/plugin/test_long_en50318.c).
 * h = 0.1 ms: the contact's own period 2 pi sqrt(7.2 / 5e4) = 75 ms and the wire's modes
 * up to the 20 Hz of interest are resolved by hundreds of steps; the sub-step matters for
 * the wheel-rail contact of the vehicle (ARCHITECTURE.md). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ro_internal.h"

static double nowSeconds(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

roStepperDef roDefaultStepperDef(void) {
    roStepperDef d;
    memset(&d, 0, sizeof d);
    d.catenary = ancfDefaultDynamicsDef();
    d.catenary.h = 1e-3;
    d.catenary.scheme = ANCF_SCHEME_MODIFIED_NEWTON;
    d.subSteps = 10;
    d.prediction = RO_WIRE_EXTRAPOLATE;
    d.cookie = RO_COOKIE_STEPPER;
    return d;
}

roStatus roStepperCreate(dWorldID world, ancfCatenary *catenary, const roStepperDef *def,
                         roStepper **out, char *err, size_t errSize) {
    if (!out) {
        ro_set_error(err, errSize, "roStepperCreate: out is NULL");
        return RO_EINVAL;
    }
    *out = NULL;
    if (!def || def->cookie != RO_COOKIE_STEPPER) {
        ro_set_error(err, errSize, "roStepperDef was not made by roDefaultStepperDef()");
        return RO_EINVAL;
    }
    if (!world) {
        ro_set_error(err, errSize, "roStepperCreate: world is NULL");
        return RO_EINVAL;
    }
    if (def->subSteps < 1 || def->subSteps > 10000) {
        ro_set_error(err, errSize,
                     "roStepperDef.subSteps = %d is out of range, expected [1, 10000]",
                     def->subSteps);
        return RO_EINVAL;
    }
    if ((unsigned)def->prediction > RO_WIRE_HOLD) {
        ro_set_error(err, errSize,
                     "roStepperDef.prediction = %d is not a roWirePrediction (EXTRAPOLATE or HOLD)",
                     (int)def->prediction);
        return RO_EINVAL;
    }
    roStatus s =
        ro_check_range(NULL, "roStepperDef.catenary.h", def->catenary.h, 0, 1, 1, 0, err, errSize);
    if (s != RO_OK) return s;
    roStepper *st = calloc(1, sizeof *st);
    if (!st) {
        ro_set_error(err, errSize, "roStepperCreate: out of memory");
        return RO_ENOMEM;
    }
    st->def = *def;
    st->world = world;
    st->cat = catenary;
    st->mesh = catenary ? ancfCatenaryMesh(catenary) : NULL;
    st->contactWire = catenary ? ancfCatenaryContactWire(catenary) : -1;
    st->H = def->catenary.h;
    st->h = st->H / def->subSteps;
    st->contacts = dJointGroupCreate(0);
    /* the contact joints carry our own depth and softness: no extra surface layer, no cap
     * on the correcting velocity (ODE's defaults, set explicitly) */
    dWorldSetContactSurfaceLayer(world, 0.0);
    dWorldSetContactMaxCorrectingVel(world, dInfinity);
    *out = st;
    return RO_OK;
}

void roStepperDestroy(roStepper *st) {
    if (!st) return;
    dJointGroupEmpty(st->contacts);
    dJointGroupDestroy(st->contacts);
    /* everything added (pantographs too) through its producer's destroy, last first */
    for (int k = st->producerCount - 1; k >= 0; k--)
        if (st->producers[k].destroy) st->producers[k].destroy(st->producers[k].self);
    ancfDynamicsDestroy(st->dyn);
    free(st->loads);
    free(st);
}

roStatus roStepperAddPantograph(roStepper *st, const roPantographDef *def, roPantograph **out,
                                char *err, size_t errSize) {
    if (out) *out = NULL;
    if (!st) {
        ro_set_error(err, errSize, "roStepperAddPantograph: stepper is NULL");
        return RO_EINVAL;
    }
    if (st->started) {
        ro_set_error(err, errSize, "roStepperAddPantograph: the stepper has started");
        return RO_ESTATE;
    }
    if (st->pantoCount >= RO_MAX_PANTOGRAPHS) {
        ro_set_error(err, errSize, "roStepperAddPantograph: at most %d pantographs",
                     RO_MAX_PANTOGRAPHS);
        return RO_EINVAL;
    }
    roPantograph *p = NULL;
    roStatus s = ro_pantograph_create(st, def, &p, err, errSize);
    if (s != RO_OK) return s;
    p->index = st->pantoCount;
    st->panto[st->pantoCount++] = p;
    ro_producer pr = {
        ro_pantograph_before,  ro_pantograph_after, NULL, ro_pantograph_destroy_self, p,
        RO_PRODUCER_PANTOGRAPH};
    s = ro_stepper_add_producer(st, pr, err, errSize);
    if (s != RO_OK) {
        st->pantoCount--;
        ro_pantograph_destroy(p);
        return s;
    }
    if (out) *out = p;
    return RO_OK;
}

roStatus ro_stepper_add_producer(roStepper *st, ro_producer pr, char *err, size_t errSize) {
    if (st->started) {
        ro_set_error(err, errSize, "the stepper has started: force producers are added before");
        return RO_ESTATE;
    }
    if (st->producerCount >= RO_MAX_PRODUCERS) {
        ro_set_error(err, errSize, "the stepper has its %d force producers already",
                     RO_MAX_PRODUCERS);
        return RO_EINVAL;
    }
    if (pr.kind < 0 || pr.kind >= RO_PRODUCER_KINDS) pr.kind = RO_PRODUCER_OTHER;
    st->producers[st->producerCount++] = pr;
    return RO_OK;
}

double ro_stepper_add_wire_load(roStepper *st, ancfPoint p, double f) {
    /* capacity: one load per pantograph and sub-step, sized at the start */
    ancfPointLoad *l = &st->loads[st->loadCount++];
    l->p = p;
    l->fx = 0.0;
    l->fz = f * (st->h / st->H);
    return l->fz;
}

roStatus roStepperSetRigidWire(roStepper *st, roRigidWireFn fn, void *user, char *err,
                               size_t errSize) {
    if (!st) {
        ro_set_error(err, errSize, "roStepperSetRigidWire: stepper is NULL");
        return RO_EINVAL;
    }
    if (st->cat) {
        ro_set_error(err, errSize, "roStepperSetRigidWire: the stepper has a catenary");
        return RO_EINVAL;
    }
    if (st->started) {
        ro_set_error(err, errSize, "roStepperSetRigidWire: the stepper has started");
        return RO_ESTATE;
    }
    st->rigidWire = fn;
    st->rigidUser = user;
    return RO_OK;
}

/* The wire's underside height under x in the mesh's current state (NaN off the wire). */
static double undersideAt(const roStepper *st, double x, double radius, ancfPoint *pt) {
    if (st->rigidWire) {
        double z = NAN, vz = 0.0;
        st->rigidWire(st->rigidUser, x, st->time, &z, &vz);
        return z - radius;
    }
    if (!st->mesh) return NAN;
    ancfPoint p = {st->contactWire, 0.0};
    if (ancfWireLocateX(st->mesh, st->contactWire, x, &p.s, NULL, 0) != ANCF_OK) return NAN;
    double r[2];
    if (ancfWireEval(st->mesh, p, r, NULL, NULL, NULL, 0) != ANCF_OK) return NAN;
    if (pt) *pt = p;
    return r[1] - radius;
}

static roStatus startModel(roStepper *st, char *err, size_t errSize);

roStatus roStepperStart(roStepper *st, char *err, size_t errSize) {
    if (!st) {
        ro_set_error(err, errSize, "roStepperStart: stepper is NULL");
        return RO_EINVAL;
    }
    if (st->broken) {
        ro_set_error(err, errSize,
                     "roStepperStart: the start or a step has failed; build a new model");
        return RO_ESTATE;
    }
    if (st->started) return RO_OK;
    /* a failed start may have solved the wire or seated some heads: the model cannot be
     * started again (ESTATE then) */
    roStatus s = startModel(st, err, errSize);
    if (s != RO_OK) st->broken = 1;
    return s;
}

static roStatus startModel(roStepper *st, char *err, size_t errSize) {
    st->loadCapacity = st->pantoCount * st->def.subSteps;
    if (st->loadCapacity > 0) {
        st->loads = calloc((size_t)st->loadCapacity, sizeof *st->loads);
        if (!st->loads) {
            ro_set_error(err, errSize, "roStepperStart: out of memory");
            return RO_ENOMEM;
        }
    }
    /* the catenary's static state under the static contact forces.  A load moves the wire's
     * material points along x (millimetres), so the point under a head after the solve is
     * not the one loaded in it: the solve is repeated with the loads at the new points until
     * they stay (|ds| < 1e-9 m, two or three solves), else the run would start with the wire
     * out of equilibrium by the load's shift along its kink (18 um measured) */
    for (int i = 0; i < st->pantoCount; i++) {
        roStatus s = ro_pantograph_static_force(st->panto[i], st, err, errSize);
        if (s != RO_OK) return s;
    }
    ancfPointLoad loads[RO_MAX_PANTOGRAPHS];
    int n = 0;
    if (st->mesh && st->pantoCount > 0) {
        for (int pass = 0; pass < 8; pass++) {
            n = 0;
            double shift = 0.0;
            for (int i = 0; i < st->pantoCount; i++) {
                roPantograph *p = st->panto[i];
                ancfPoint pt;
                double x = ro_pantograph_head_x(p);
                if (isnan(undersideAt(st, x, p->def.contact.wireRadius, &pt))) continue;
                if (pass > 0 && fabs(pt.s - loads[n].p.s) > shift)
                    shift = fabs(pt.s - loads[n].p.s);
                loads[n].p = pt;
                loads[n].fx = 0.0;
                loads[n].fz = p->staticForce;
                n++;
            }
            if (n == 0 || (pass > 0 && shift < 1e-9)) break;
            ancfStaticDef sd = ancfDefaultStaticDef();
            sd.loads = loads;
            sd.loadCount = n;
            ancfStatus as = ancfStaticSolve(st->mesh, &sd, NULL, err, errSize);
            if (as != ANCF_OK) return (roStatus)as;
        }
    }
    for (int i = 0; i < st->pantoCount; i++) {
        roPantograph *p = st->panto[i];
        double zu = undersideAt(st, ro_pantograph_head_x(p), p->def.contact.wireRadius, NULL);
        roStatus s = ro_pantograph_start(p, st, zu, err, errSize);
        if (s != RO_OK) return s;
    }
    if (st->mesh) {
        /* the static contact forces act in the start state: the wire starts at rest */
        ancfDynamicsDef dd = st->def.catenary;
        dd.startLoads = loads;
        dd.startLoadCount = n;
        ancfStatus as = ancfDynamicsCreate(st->mesh, &dd, &st->dyn, err, errSize);
        if (as != ANCF_OK) return (roStatus)as;
    }
    st->waveSpeed = NAN;
    if (st->cat) { /* the contact wire's wave speed sqrt(T / rhoA) */
        const ancfCatenaryDef *cd = ancfCatenaryGetDef(st->cat);
        st->waveSpeed = sqrt(cd->contactWire.tension / cd->contactWire.rhoA);
    }
    st->started = 1;
    return RO_OK;
}

static int finite3(const dReal *v) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

/* A NaN or infinity in a pantograph body's state, or in the forces on it when forces is 1:
 * the status and the place.  Checked before every dWorldStep (ODE itself aborts on a NaN,
 * in its quaternion normalisation) and after it. */
static roStatus checkBodies(const roStepper *st, double t, int forces, char *err, size_t errSize) {
    for (int i = 0; i < st->pantoCount; i++) {
        const roPantograph *p = st->panto[i];
        for (int k = 0; k < p->def.levelCount; k++) {
            dBodyID b = p->body[k];
            int bad = !finite3(dBodyGetPosition(b)) || !finite3(dBodyGetLinearVel(b)) ||
                      !finite3(dBodyGetAngularVel(b));
            int badForce = forces && (!finite3(dBodyGetForce(b)) || !finite3(dBodyGetTorque(b)));
            if (bad || badForce) {
                ro_set_error(err, errSize,
                             "t = %.6f s: %s level %d: %s not finite (a contact or spring too "
                             "stiff for the ODE sub-step, or a NaN set from outside?)",
                             t, p->name, k, bad ? "position or velocity" : "force");
                return RO_ENAN;
            }
        }
    }
    return RO_OK;
}

/* Every producer's before (after = 0) or after (after = 1) call for the sub-step at t, in the
 * fixed order, with the wall time charged to the producers' kinds (a clock reading where
 * the kind changes, not one per producer: the vehicle's 23 producers come in 3 runs). */
static roStatus callProducers(roStepper *st, int after, double t, char *err, size_t errSize) {
    roStatus s = RO_OK;
    int kind = -1;
    double tk = 0.0;
    for (int k = 0; k < st->producerCount && s == RO_OK; k++) {
        const ro_producer *pr = &st->producers[k];
        if (pr->kind != kind) {
            double n = nowSeconds();
            if (kind >= 0) st->timeKind[kind] += n - tk;
            kind = pr->kind;
            tk = n;
        }
        if (!after)
            s = pr->before(pr->self, st, t, st->h, err, errSize);
        else if (pr->after)
            s = pr->after(pr->self, st, t, st->h, err, errSize);
    }
    if (kind >= 0) st->timeKind[kind] += nowSeconds() - tk;
    return s;
}

/* One macro step of the whole model. */
roStatus roStepperStep(roStepper *st, char *err, size_t errSize) {
    if (!st) {
        ro_set_error(err, errSize, "roStepperStep: stepper is NULL");
        return RO_EINVAL;
    }
    if (st->broken) {
        ro_set_error(err, errSize, "roStepperStep: the run has failed; build a new model");
        return RO_ESTATE;
    }
    roStatus s = roStepperStart(st, err, errSize);
    if (s != RO_OK) return s;
    st->stepStart = st->time;
    st->loadCount = 0;
    for (int j = 0; j < st->def.subSteps; j++) {
        double t = st->time + j * st->h;
        double t0 = nowSeconds();
        s = callProducers(st, 0, t, err, errSize);
        if (s == RO_OK) s = checkBodies(st, t, 1, err, errSize);
        for (int k = 0; k < st->producerCount && s == RO_OK; k++)
            if (st->producers[k].check)
                s = st->producers[k].check(st->producers[k].self, t, 1, err, errSize);
        double t1 = nowSeconds();
        if (s == RO_OK) dWorldStep(st->world, st->h);
        double t2 = nowSeconds();
        if (s == RO_OK) s = callProducers(st, 1, t, err, errSize);
        dJointGroupEmpty(st->contacts);
        if (s == RO_OK) s = checkBodies(st, t + st->h, 0, err, errSize);
        for (int k = 0; k < st->producerCount && s == RO_OK; k++)
            if (st->producers[k].check)
                s = st->producers[k].check(st->producers[k].self, t + st->h, 0, err, errSize);
        st->timeCoupling += (t1 - t0) + (nowSeconds() - t2);
        st->timeOde += t2 - t1;
        if (s != RO_OK) {
            st->broken = 1;
            return s;
        }
    }
    unsigned warn = 0;
    if (st->dyn) {
        double t0 = nowSeconds();
        ancfStepReport rep;
        ancfStatus as = ancfDynamicsStep(st->dyn, st->loads, st->loadCount, &rep, err, errSize);
        st->timeCatenary += nowSeconds() - t0;
        if (as != ANCF_OK) {
            st->broken = 1;
            return (roStatus)as;
        }
        if (rep.warnings) warn |= 1u << RO_WARN_CATENARY_SOLVER;
    }
    st->time += st->H;
    double c = st->waveSpeed;
    unsigned all = warn;
    for (int i = 0; i < st->pantoCount; i++) {
        roPantograph *p = st->panto[i];
        double v = dBodyGetLinearVel(p->body[0])[0];
        if (isfinite(c) && fabs(v) >= RO_WAVE_SPEED_WARNING * c)
            p->macroWarnings |= 1u << RO_WARN_NEAR_WAVE_SPEED;
        p->macroWarnings |= warn;
        all |= p->macroWarnings;
        ro_pantograph_end_macro(p, st->time, st->H);
    }
    for (int w = 0; w < RO_WARN_COUNT; w++)
        if (all & (1u << w)) st->warningCount[w]++;
    return RO_OK;
}

double roStepperTime(const roStepper *st) { return st ? st->time : NAN; }
double roStepperMacroStep(const roStepper *st) { return st ? st->H : NAN; }
int roStepperPantographCount(const roStepper *st) { return st ? st->pantoCount : 0; }
roPantograph *roStepperPantograph(roStepper *st, int i) {
    if (!st || i < 0 || i >= st->pantoCount) return NULL;
    return st->panto[i];
}
ancfDynamics *roStepperCatenaryDynamics(roStepper *st) { return st ? st->dyn : NULL; }
long roStepperWarningCount(const roStepper *st, roWarning w) {
    if (!st || (unsigned)w >= RO_WARN_COUNT) return -1;
    return st->warningCount[w];
}
void roStepperTimings(const roStepper *st, double *catenary, double *ode, double *coupling) {
    if (catenary) *catenary = st ? st->timeCatenary : NAN;
    if (ode) *ode = st ? st->timeOde : NAN;
    if (coupling) *coupling = st ? st->timeCoupling : NAN;
}
void roStepperProducerTimings(const roStepper *st, double *pantograph, double *wheelRail,
                              double *suspension, double *other) {
    if (pantograph) *pantograph = st ? st->timeKind[RO_PRODUCER_PANTOGRAPH] : NAN;
    if (wheelRail) *wheelRail = st ? st->timeKind[RO_PRODUCER_WHEEL_RAIL] : NAN;
    if (suspension) *suspension = st ? st->timeKind[RO_PRODUCER_SUSPENSION] : NAN;
    if (other) *other = st ? st->timeKind[RO_PRODUCER_OTHER] : NAN;
}
