/* suspension.c - spring-damper elements between two bodies (or a body and the ground).
 *
 * The law and its frames are in railode.h.  Notes on the choices:
 *
 * Rate.  d_i' is the exact time derivative of d_i = e_i . (p2 - p1) with e_i turning with
 * body1 (de_i/dt = w1 x e_i): e_i . (v2 - v1) + (w1 x e_i) . (p2 - p1)
 * = e_i . (v2 - v1 - w1 x (p2 - p1)).  The bare projection e_i . (v2 - v1) would damp a
 * rigid rotation of the two bodies together (an element between a car body and its bogie
 * would resist the vehicle's yaw in a curve); this one is zero for any rigid motion.
 *
 * Line of action.  The forces on the two bodies are equal and opposite, and act on one
 * line: applying -f at p1 and f at p2 would add the couple (p2 - p1) x f to the system
 * whenever f is not along p2 - p1 (a lateral force on a tall secondary spring, any force of
 * an anisotropic element), and the system's angular momentum would drift.  Along one line,
 * the moment f x (p2 - p1) is carried by the bodies as forceAt shares it.  With forceAt = 1
 * the forces are minus the gradient of V = sum (k_i (d_i - n_i)^2 / 2 - P_i d_i) with
 * respect to the positions and orientation of both bodies: the torque on body1 from
 * turning its frame is dV/dtheta1 = -(f x (p2 - p1)), which is what -f applied at p2
 * rather than at p1 gives body1 (the default, railode.h).
 *
 * Rotation.  theta is the rotation vector of D = R1^T R2 N^T (N: R1^T R2 at placement), the
 * relative rotation in body1's frame, projected on the element axes; it is exact for a
 * rotation about one element axis (an anti-roll bar twisted in roll) and mixes the axes at
 * second order otherwise.  The torques on the two bodies are equal and opposite. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ro_internal.h"

struct roSuspension {
    roSuspensionDef def;
    char name[64];
    double nominalRot[9]; /* N = R1^T R2 at placement, row-major */
    roSuspensionState state;
};

static roSuspensionDef baseDef(void) {
    roSuspensionDef d;
    memset(&d, 0, sizeof d);
    d.body1 = d.body2 = NULL;
    d.axes[0] = d.axes[4] = d.axes[8] = 1.0;
    d.nominalFromPlacement = 1;
    d.forceAt = 1.0;
    d.law = RO_SPRING_LINEAR;
    d.name = NULL;
    d.cookie = RO_COOKIE_SUSPENSION;
    return d;
}

roSuspensionDef roDefaultSuspensionDef(void) {
    roSuspensionDef d = baseDef();
    d.stiffness[2] = 5e4;
    d.damping[2] = 1e4;
    return d;
}

roSuspensionDef roDefaultSecondarySuspensionDef(void) {
    roSuspensionDef d = baseDef();
    d.stiffness[2] = 8.6e4;
    d.damping[2] = 3e4;
    return d;
}

roSuspensionDef roDefaultYawDamperDef(void) {
    roSuspensionDef d = baseDef();
    d.damping[0] = NAN;
    return d;
}

roSuspensionDef roDefaultAntiRollBarDef(void) {
    roSuspensionDef d = baseDef();
    d.rotStiffness[0] = NAN;
    return d;
}

static roStatus checkVector(const char *field, const double *v, double lo, double hi, char *err,
                            size_t errSize) {
    char name[64];
    for (int i = 0; i < 3; i++) {
        snprintf(name, sizeof name, "roSuspensionDef.%s[%d]", field, i);
        roStatus s = ro_check_range(NULL, name, v[i], lo, 0, hi, 0, err, errSize);
        if (s != RO_OK) return s;
    }
    return RO_OK;
}

static double norm3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

roStatus roSuspensionDefValidate(const roSuspensionDef *def, char *err, size_t errSize) {
    if (!def || def->cookie != RO_COOKIE_SUSPENSION) {
        ro_set_error(err, errSize,
                     "roSuspensionDef was not made by roDefaultSuspensionDef() (or another "
                     "roDefault...Def of the suspension)");
        return RO_EINVAL;
    }
    if (!def->body1) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.body1 is NULL, expected an ODE body (body2 may be NULL: "
                     "the ground)");
        return RO_EINVAL;
    }
    if (def->body2 == def->body1) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.body2 is body1, expected another body or NULL (the "
                     "ground)");
        return RO_EINVAL;
    }
    roStatus s;
    if ((s = checkVector("point1", def->point1, -INFINITY, INFINITY, err, errSize)) != RO_OK ||
        (s = checkVector("point2", def->point2, -INFINITY, INFINITY, err, errSize)) != RO_OK)
        return s;
    double r1 = norm3(def->point1);
    if (r1 > RO_SUSPENSION_MAX_ARM) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.point1 = (%g, %g, %g) m lies %g m from body1's centre of "
                     "mass, expected at most RO_SUSPENSION_MAX_ARM = %g m",
                     def->point1[0], def->point1[1], def->point1[2], r1, RO_SUSPENSION_MAX_ARM);
        return RO_EINVAL;
    }
    double r2 = norm3(def->point2);
    if (def->body2 && r2 > RO_SUSPENSION_MAX_ARM) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.point2 = (%g, %g, %g) m lies %g m from body2's centre of "
                     "mass, expected at most RO_SUSPENSION_MAX_ARM = %g m",
                     def->point2[0], def->point2[1], def->point2[2], r2, RO_SUSPENSION_MAX_ARM);
        return RO_EINVAL;
    }
    char name[64];
    for (int i = 0; i < 9; i++) {
        snprintf(name, sizeof name, "roSuspensionDef.axes[%d]", i);
        if ((s = ro_check_range(NULL, name, def->axes[i], -1, 0, 1, 0, err, errSize)) != RO_OK)
            return s;
    }
    const double *E = def->axes;
    for (int i = 0; i < 3; i++)
        for (int j = i; j < 3; j++) {
            double dot =
                E[3 * i] * E[3 * j] + E[3 * i + 1] * E[3 * j + 1] + E[3 * i + 2] * E[3 * j + 2];
            double want = i == j ? 1.0 : 0.0;
            if (fabs(dot - want) > 1e-9) {
                ro_set_error(err, errSize,
                             "roSuspensionDef.axes: rows %d . %d = %.12g, expected %g (the rows "
                             "are the element's axes, orthonormal to 1e-9)",
                             i, j, dot, want);
                return RO_EINVAL;
            }
        }
    double det = E[0] * (E[4] * E[8] - E[5] * E[7]) - E[1] * (E[3] * E[8] - E[5] * E[6]) +
                 E[2] * (E[3] * E[7] - E[4] * E[6]);
    if (det < 0.0) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.axes: determinant %.12g, expected +1 (a right-handed "
                     "frame: row z = row x cross row y)",
                     det);
        return RO_EINVAL;
    }
    if ((s = checkVector("stiffness", def->stiffness, 0, 1e10, err, errSize)) != RO_OK ||
        (s = checkVector("damping", def->damping, 0, 1e8, err, errSize)) != RO_OK ||
        (s = checkVector("preload", def->preload, -1e8, 1e8, err, errSize)) != RO_OK)
        return s;
    if (def->nominalFromPlacement != 0 && def->nominalFromPlacement != 1) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.nominalFromPlacement = %d is out of range, expected [0, 1]",
                     def->nominalFromPlacement);
        return RO_EINVAL;
    }
    if (!def->nominalFromPlacement &&
        (s = checkVector("nominal", def->nominal, -RO_SUSPENSION_MAX_ARM, RO_SUSPENSION_MAX_ARM,
                         err, errSize)) != RO_OK)
        return s;
    if ((s = checkVector("rotStiffness", def->rotStiffness, 0, 1e10, err, errSize)) != RO_OK ||
        (s = checkVector("rotDamping", def->rotDamping, 0, 1e8, err, errSize)) != RO_OK)
        return s;
    if ((s = ro_check_range(NULL, "roSuspensionDef.forceAt", def->forceAt, 0, 0, 1, 0, err,
                            errSize)) != RO_OK)
        return s;
    if ((unsigned)def->law != RO_SPRING_LINEAR) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.law = %d is not a roSpringLaw (RO_SPRING_LINEAR)",
                     (int)def->law);
        return RO_EINVAL;
    }
    return RO_OK;
}

/* Rotation vector of the rotation matrix D (row-major 3x3) through its unit quaternion
 * (Shepperd's choice of the largest component, so no division by a small number). */
static void rotationVector(const double *D, double th[3]) {
    double tr = D[0] + D[4] + D[8], w, x, y, z;
    if (tr >= D[0] && tr >= D[4] && tr >= D[8]) {
        double r = sqrt(1.0 + tr) * 2.0; /* 4 w */
        w = 0.25 * r;
        x = (D[7] - D[5]) / r;
        y = (D[2] - D[6]) / r;
        z = (D[3] - D[1]) / r;
    } else if (D[0] >= D[4] && D[0] >= D[8]) {
        double r = sqrt(1.0 + D[0] - D[4] - D[8]) * 2.0; /* 4 x */
        w = (D[7] - D[5]) / r;
        x = 0.25 * r;
        y = (D[1] + D[3]) / r;
        z = (D[2] + D[6]) / r;
    } else if (D[4] >= D[8]) {
        double r = sqrt(1.0 + D[4] - D[0] - D[8]) * 2.0; /* 4 y */
        w = (D[2] - D[6]) / r;
        x = (D[1] + D[3]) / r;
        y = 0.25 * r;
        z = (D[5] + D[7]) / r;
    } else {
        double r = sqrt(1.0 + D[8] - D[0] - D[4]) * 2.0; /* 4 z */
        w = (D[3] - D[1]) / r;
        x = (D[2] + D[6]) / r;
        y = (D[5] + D[7]) / r;
        z = 0.25 * r;
    }
    if (w < 0.0) {
        w = -w;
        x = -x;
        y = -y;
        z = -z;
    }
    double n = sqrt(x * x + y * y + z * z);
    double scale = n > 1e-12 ? 2.0 * atan2(n, w) / n : 2.0 / w; /* angle / sin(angle / 2) */
    th[0] = scale * x;
    th[1] = scale * y;
    th[2] = scale * z;
}

/* Body orientation as a row-major 3x3 (identity for the ground). */
static void rotationOf(dBodyID b, double R[9]) {
    if (!b) {
        for (int i = 0; i < 9; i++)
            R[i] = i % 4 == 0 ? 1.0 : 0.0;
        return;
    }
    const dReal *r = dBodyGetRotation(b); /* 3x4 row-major */
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            R[3 * i + j] = r[4 * i + j];
}

/* R1^T R2, row-major. */
static void relativeRotation(const roSuspension *s, double M[9]) {
    double R1[9], R2[9];
    rotationOf(s->def.body1, R1);
    rotationOf(s->def.body2, R2);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            M[3 * i + j] = R1[i] * R2[j] + R1[3 + i] * R2[3 + j] + R1[6 + i] * R2[6 + j];
}

/* The element's kinematics and forces for the bodies' state now. */
static void evaluate(const roSuspension *s, roSuspensionState *o) {
    const roSuspensionDef *d = &s->def;
    memset(o, 0, sizeof *o);
    o->time = NAN;
    double R1[9];
    rotationOf(d->body1, R1);
    double e[3][3]; /* world axes e_i = R1 E_i */
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++)
            e[i][k] = R1[3 * k] * d->axes[3 * i] + R1[3 * k + 1] * d->axes[3 * i + 1] +
                      R1[3 * k + 2] * d->axes[3 * i + 2];
    dVector3 p1, v1, p2 = {d->point2[0], d->point2[1], d->point2[2], 0}, v2 = {0, 0, 0, 0};
    dBodyGetRelPointPos(d->body1, d->point1[0], d->point1[1], d->point1[2], p1);
    dBodyGetRelPointVel(d->body1, d->point1[0], d->point1[1], d->point1[2], v1);
    if (d->body2) {
        dBodyGetRelPointPos(d->body2, d->point2[0], d->point2[1], d->point2[2], p2);
        dBodyGetRelPointVel(d->body2, d->point2[0], d->point2[1], d->point2[2], v2);
    }
    const dReal *w1 = dBodyGetAngularVel(d->body1);
    double dl[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
    double rel[3] = {v2[0] - v1[0] - (w1[1] * dl[2] - w1[2] * dl[1]),
                     v2[1] - v1[1] - (w1[2] * dl[0] - w1[0] * dl[2]),
                     v2[2] - v1[2] - (w1[0] * dl[1] - w1[1] * dl[0])};
    double w2[3] = {0, 0, 0};
    if (d->body2) {
        const dReal *w = dBodyGetAngularVel(d->body2);
        w2[0] = w[0];
        w2[1] = w[1];
        w2[2] = w[2];
    }
    /* relative rotation from the placement: D = (R1^T R2) N^T, in body1's frame */
    double M[9], D[9], thb[3];
    relativeRotation(s, M);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            D[3 * i + j] = M[3 * i] * s->nominalRot[3 * j] +
                           M[3 * i + 1] * s->nominalRot[3 * j + 1] +
                           M[3 * i + 2] * s->nominalRot[3 * j + 2];
    rotationVector(D, thb);
    for (int i = 0; i < 3; i++) {
        const double *ei = e[i];
        o->displacement[i] = ei[0] * dl[0] + ei[1] * dl[1] + ei[2] * dl[2];
        o->deflection[i] = o->displacement[i] - d->nominal[i];
        o->velocity[i] = ei[0] * rel[0] + ei[1] * rel[1] + ei[2] * rel[2];
        /* f_i = P_i - k_i (d_i - n_i) - c_i d_i' (railode.h) */
        o->force[i] =
            d->preload[i] - d->stiffness[i] * o->deflection[i] - d->damping[i] * o->velocity[i];
        o->rotation[i] =
            d->axes[3 * i] * thb[0] + d->axes[3 * i + 1] * thb[1] + d->axes[3 * i + 2] * thb[2];
        o->rotationRate[i] =
            ei[0] * (w2[0] - w1[0]) + ei[1] * (w2[1] - w1[1]) + ei[2] * (w2[2] - w1[2]);
        o->torque[i] = -d->rotStiffness[i] * o->rotation[i] - d->rotDamping[i] * o->rotationRate[i];
    }
    for (int k = 0; k < 3; k++) {
        o->forceWorld[k] = o->force[0] * e[0][k] + o->force[1] * e[1][k] + o->force[2] * e[2][k];
        o->torqueWorld[k] =
            o->torque[0] * e[0][k] + o->torque[1] * e[1][k] + o->torque[2] * e[2][k];
        o->forcePoint[k] = p1[k] + d->forceAt * dl[k];
    }
}

static int finite3(const dReal *v) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

static roStatus suspensionCheck(void *self, double t, int forces, char *err, size_t errSize) {
    const roSuspension *s = self;
    dBodyID b[2] = {s->def.body1, s->def.body2};
    for (int k = 0; k < 2; k++) {
        if (!b[k]) continue;
        int bad = !finite3(dBodyGetPosition(b[k])) || !finite3(dBodyGetLinearVel(b[k])) ||
                  !finite3(dBodyGetAngularVel(b[k]));
        int badForce = forces && (!finite3(dBodyGetForce(b[k])) || !finite3(dBodyGetTorque(b[k])));
        if (bad || badForce) {
            ro_set_error(err, errSize,
                         "t = %.6f s: %s: body%d's %s not finite (an element too stiff for the "
                         "ODE sub-step, or a NaN set from outside?)",
                         t, s->name, k + 1, bad ? "position or velocity" : "force");
            return RO_ENAN;
        }
    }
    return RO_OK;
}

static roStatus suspensionBefore(void *self, roStepper *st, double t, double h, char *err,
                                 size_t errSize) {
    (void)st;
    (void)h;
    (void)err;
    (void)errSize;
    roSuspension *s = self;
    roSuspensionState *o = &s->state;
    evaluate(s, o);
    o->time = t;
    const double *f = o->forceWorld, *q = o->forcePoint, *T = o->torqueWorld;
    dBodyAddForceAtPos(s->def.body1, -f[0], -f[1], -f[2], q[0], q[1], q[2]);
    dBodyAddTorque(s->def.body1, -T[0], -T[1], -T[2]);
    if (s->def.body2) {
        dBodyAddForceAtPos(s->def.body2, f[0], f[1], f[2], q[0], q[1], q[2]);
        dBodyAddTorque(s->def.body2, T[0], T[1], T[2]);
    }
    return RO_OK;
}

/* The producer's destroy: the stepper owns its elements. */
static void suspensionDestroy(void *self) { free(self); }

roStatus roStepperAddSuspension(roStepper *st, const roSuspensionDef *def, roSuspension **out,
                                char *err, size_t errSize) {
    if (!out) {
        ro_set_error(err, errSize,
                     "roStepperAddSuspension: out is NULL (the caller owns the "
                     "element)");
        return RO_EINVAL;
    }
    *out = NULL;
    if (!st) {
        ro_set_error(err, errSize, "roStepperAddSuspension: stepper is NULL");
        return RO_EINVAL;
    }
    roStatus s = roSuspensionDefValidate(def, err, errSize);
    if (s != RO_OK) return s;
    if (st->started) {
        ro_set_error(err, errSize, "roStepperAddSuspension: the stepper has started");
        return RO_ESTATE;
    }
    if (dBodyGetWorld(def->body1) != st->world) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.body1 belongs to another ODE world than the stepper's");
        return RO_EINVAL;
    }
    if (def->body2 && dBodyGetWorld(def->body2) != st->world) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.body2 belongs to another ODE world than the stepper's");
        return RO_EINVAL;
    }
    roSuspension *e = calloc(1, sizeof *e);
    if (!e) {
        ro_set_error(err, errSize, "roStepperAddSuspension: out of memory");
        return RO_ENOMEM;
    }
    e->def = *def;
    snprintf(e->name, sizeof e->name, "%s", def->name ? def->name : "suspension");
    e->def.name = e->name;
    for (int i = 0; i < 9; i++)
        e->nominalRot[i] = i % 4 == 0 ? 1.0 : 0.0;
    if (e->def.nominalFromPlacement)
        for (int i = 0; i < 3; i++)
            e->def.nominal[i] = 0.0;
    roSuspensionState now;
    evaluate(e, &now);
    double len = norm3(now.displacement);
    if (!(len <= RO_SUSPENSION_MAX_ARM)) {
        ro_set_error(err, errSize,
                     "roSuspensionDef.point2: the element is %g m long at its placement "
                     "(point1 to point2), expected at most RO_SUSPENSION_MAX_ARM = %g m",
                     len, RO_SUSPENSION_MAX_ARM);
        free(e);
        return RO_EINVAL;
    }
    if (e->def.nominalFromPlacement)
        for (int i = 0; i < 3; i++)
            e->def.nominal[i] = now.displacement[i];
    relativeRotation(e, e->nominalRot);
    ro_producer pr = {suspensionBefore,  NULL, suspensionCheck,
                      suspensionDestroy, e,    RO_PRODUCER_SUSPENSION};
    s = ro_stepper_add_producer(st, pr, err, errSize);
    if (s != RO_OK) {
        free(e);
        return s;
    }
    evaluate(e, &e->state);
    *out = e;
    return RO_OK;
}

void roSuspensionGetState(const roSuspension *s, roSuspensionState *out) {
    if (!out) return;
    if (!s) {
        memset(out, 0, sizeof *out);
        return;
    }
    *out = s->state;
}

void roSuspensionEvaluate(const roSuspension *s, roSuspensionState *out) {
    if (!out) return;
    if (!s) {
        memset(out, 0, sizeof *out);
        return;
    }
    evaluate(s, out);
}

const roSuspensionDef *roSuspensionGetDef(const roSuspension *s) { return s ? &s->def : NULL; }
