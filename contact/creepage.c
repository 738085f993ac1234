/* creepage.c - creepages of a contact point from wheel and rail kinematics (seed eq. 10-11),
 * in the rolling frame of wr_creep.h. */
#include "wr_creep.h"
#include "wr_internal.h"

#include <math.h>
#include <stdio.h>

wrCreepage wrDefaultCreepage(void) {
    wrCreepage c = {0.0, 0.0, 0.0, 1};
    return c;
}

static double dot3(const double *u, const double *v) {
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

static int finite3(const double *v) { return isfinite(v[0]) && isfinite(v[1]) && isfinite(v[2]); }

wrStatus wrCreepages(const wrCreepKinematics *k, wrCreepage *c, char *err, size_t errSize) {
    if (!k || !c) {
        wr_set_error(err, errSize, "wrCreepages: the kinematics or creepage pointer is NULL");
        return WR_EINVAL;
    }
    const double *vecs[7] = {k->vWheel, k->vRail, k->wWheel, k->wRail, k->t1, k->t2, k->n};
    const char *names[7] = {"vWheel", "vRail", "wWheel", "wRail", "t1", "t2", "n"};
    for (int i = 0; i < 7; i++) {
        if (!finite3(vecs[i])) {
            wr_set_error(err, errSize, "wrCreepKinematics.%s is not a finite vector", names[i]);
            return WR_EINVAL;
        }
    }
    if (!isfinite(k->V) || fabs(k->V) < 1e-3) {
        wr_set_error(err, errSize,
                     "wrCreepKinematics.V = %g is out of range, expected |V| >= 1e-3 (the rolling "
                     "speed, m/s)",
                     k->V);
        return WR_EINVAL;
    }
    /* orthonormal, right-handed frame: t1 x t2 = n */
    double cr[3] = {k->t1[1] * k->t2[2] - k->t1[2] * k->t2[1],
                    k->t1[2] * k->t2[0] - k->t1[0] * k->t2[2],
                    k->t1[0] * k->t2[1] - k->t1[1] * k->t2[0]};
    double dev = fabs(dot3(k->t1, k->t1) - 1.0) + fabs(dot3(k->t2, k->t2) - 1.0) +
                 fabs(dot3(k->t1, k->t2)) + fabs(cr[0] - k->n[0]) + fabs(cr[1] - k->n[1]) +
                 fabs(cr[2] - k->n[2]);
    if (!(dev <= 1e-6)) {
        wr_set_error(err, errSize,
                     "wrCreepKinematics.t1, t2, n are not orthonormal with t1 x t2 = n "
                     "(deviation %g, expected <= 1e-6)",
                     dev);
        return WR_EINVAL;
    }
    double dv[3] = {k->vWheel[0] - k->vRail[0], k->vWheel[1] - k->vRail[1],
                    k->vWheel[2] - k->vRail[2]};
    double dw[3] = {k->wWheel[0] - k->wRail[0], k->wWheel[1] - k->wRail[1],
                    k->wWheel[2] - k->wRail[2]};
    /* seed eq. 10-11; dividing by the signed V expresses xi, eta in the rolling frame
     * (sign(V) t1, sign(V) t2), while the spin about n keeps its sign: divide by |V| */
    c->xi = dot3(dv, k->t1) / k->V;
    c->eta = dot3(dv, k->t2) / k->V;
    c->phi = dot3(dw, k->n) / fabs(k->V);
    c->direction = k->V > 0.0 ? 1 : -1;
    return WR_OK;
}
