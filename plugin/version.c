/* version.c - library version and the spring-damper to ERP/CFM mapping. */
#include <math.h>

#include "ro_internal.h"

#ifndef RAILODE_VERSION_STRING
#define RAILODE_VERSION_STRING "0.0.0"
#endif

const char *roVersion(void) { return RAILODE_VERSION_STRING; }

roStatus roSoftnessFromSpringDamper(double h, double k, double c, double *erp, double *cfm,
                                    char *err, size_t errSize) {
    /* The implicit spring-damper an ODE constraint row represents: the row's force
     * lambda = -(k x + c xdot) integrated by ODE's first-order step gives ERP and CFM
     * as below (ODE manual section 3.8 "Soft constraint and constraint force mixing"). */
    const char *fn = "roSoftnessFromSpringDamper";
    roStatus st = ro_check_range(fn, "h", h, 0.0, 1, INFINITY, 1, err, errSize);
    if (st == RO_OK) st = ro_check_range(fn, "k", k, 0.0, 0, INFINITY, 1, err, errSize);
    if (st == RO_OK) st = ro_check_range(fn, "c", c, 0.0, 0, INFINITY, 1, err, errSize);
    if (st != RO_OK) return st;
    double d = h * k + c;
    if (!(d > 0.0) || !isfinite(d)) {
        ro_set_error(err, errSize,
                     "%s: h k + c = %g with h = %g, k = %g, c = %g, expected finite and > 0 "
                     "(k = c = 0 is a free joint, which no softness represents)",
                     fn, d, h, k, c);
        return RO_EINVAL;
    }
    if (erp) *erp = h * k / d;
    if (cfm) *cfm = 1.0 / d;
    return RO_OK;
}
