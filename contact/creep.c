/* creep.c - the common creep-force interface: defaults, input checks, the choice of method,
 * and the two grid-free laws that are a few lines each (Kalker's linear theory and the
 * Shen-Hedrick-Elkins saturation).  FASTSIM is in fastsim.c, Polach in polach.c.
 *
 * Each public call validates once and looks Kalker's table up once: the checks live in
 * the public functions, the arithmetic in unchecked kernels (wr_internal.h)
 * that take the looked-up coefficients; wrCreepForces and the per-method functions call
 * the same kernels, so they agree bit for bit. */
#include "wr_creep.h"
#include "wr_internal.h"

#include <math.h>
#include <stdio.h>

wrCreepDef wrDefaultCreepDef(void) {
    wrCreepDef d;
    d.method = WR_CREEP_FASTSIM;
    d.a = 6e-3;
    d.b = 4e-3;
    d.N = 1e5;
    d.G = 82e9;
    d.nu = 0.28;
    d.mu = 0.3;
    d.nx = 20;
    d.ny = 20;
    d.bound = WR_BOUND_PARABOLIC;
    d.polachKA = 1.0;
    d.polachKS = 1.0;
    d.cookie = WR_CREEP_DEF_MAGIC;
    return d;
}

const char *wrCreepMethodName(wrCreepMethod m) {
    switch (m) {
    case WR_CREEP_LINEAR:
        return "linear";
    case WR_CREEP_FASTSIM:
        return "fastsim";
    case WR_CREEP_POLACH:
        return "polach";
    case WR_CREEP_SHE:
        return "she";
    }
    return "unknown";
}

wrStatus wrCreepDefValidate(const wrCreepDef *d, char *err, size_t errSize) {
    if (!wr_check_cookie(d ? &d->cookie : NULL, WR_CREEP_DEF_MAGIC, "wrCreepDef",
                         "wrDefaultCreepDef", err, errSize))
        return WR_EINVAL;
    if ((int)d->method < (int)WR_CREEP_LINEAR || (int)d->method > (int)WR_CREEP_SHE) {
        wr_set_error(err, errSize,
                     "wrCreepDef.method = %d is not a wrCreepMethod, expected WR_CREEP_LINEAR, "
                     "_FASTSIM, _POLACH or _SHE",
                     (int)d->method);
        return WR_EINVAL;
    }
    /* WR_CREEP_SEMI_AXIS_MIN: wr_creep.h (a contact patch, not a point) */
    if (!wr_check_range("wrCreepDef.a", d->a, WR_CREEP_SEMI_AXIS_MIN, WR_CLOSED, INFINITY, WR_OPEN,
                        err, errSize) ||
        !wr_check_range("wrCreepDef.b", d->b, WR_CREEP_SEMI_AXIS_MIN, WR_CLOSED, INFINITY, WR_OPEN,
                        err, errSize) ||
        !wr_check_range("wrCreepDef.a/b (Kalker's table)", d->a / d->b, 0.1, WR_CLOSED, 10.0,
                        WR_CLOSED, err, errSize) ||
        !wr_check_range("wrCreepDef.N", d->N, 0.0, WR_CLOSED, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrCreepDef.G", d->G, 0.0, WR_OPEN, INFINITY, WR_OPEN, err, errSize) ||
        !wr_check_range("wrCreepDef.nu", d->nu, 0.0, WR_CLOSED, 0.5, WR_CLOSED, err, errSize) ||
        !wr_check_range("wrCreepDef.mu", d->mu, 0.0, WR_CLOSED, INFINITY, WR_OPEN, err, errSize))
        return WR_EINVAL;
    if (d->method == WR_CREEP_FASTSIM) {
        if (!wr_check_int("wrCreepDef.nx", d->nx, 1, 1000, err, errSize) ||
            !wr_check_int("wrCreepDef.ny", d->ny, 1, 1000, err, errSize))
            return WR_EINVAL;
        if ((int)d->bound != (int)WR_BOUND_PARABOLIC && (int)d->bound != (int)WR_BOUND_ELLIPTIC) {
            wr_set_error(err, errSize,
                         "wrCreepDef.bound = %d is not a wrTractionBound, expected "
                         "WR_BOUND_PARABOLIC or WR_BOUND_ELLIPTIC",
                         (int)d->bound);
            return WR_EINVAL;
        }
    }
    if (d->method == WR_CREEP_POLACH) {
        if (!wr_check_range("wrCreepDef.polachKA", d->polachKA, 0.0, WR_OPEN, 1.0, WR_CLOSED, err,
                            errSize) ||
            !wr_check_range("wrCreepDef.polachKS", d->polachKS, 0.0, WR_OPEN, 1.0, WR_CLOSED, err,
                            errSize))
            return WR_EINVAL;
    }
    return WR_OK;
}

wrStatus wrCreepageValidate(const wrCreepage *c, char *err, size_t errSize) {
    if (!c) {
        wr_set_error(err, errSize, "wrCreepageValidate: the creepage is NULL");
        return WR_EINVAL;
    }
    if (!wr_check_range("wrCreepage.xi", c->xi, -INFINITY, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrCreepage.eta", c->eta, -INFINITY, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize) ||
        !wr_check_range("wrCreepage.phi", c->phi, -INFINITY, WR_OPEN, INFINITY, WR_OPEN, err,
                        errSize))
        return WR_EINVAL;
    if (c->direction != 1 && c->direction != -1) {
        wr_set_error(err, errSize, "wrCreepage.direction = %d, expected +1 or -1", c->direction);
        return WR_EINVAL;
    }
    return WR_OK;
}

/* def (with def->method's fields), then the creepage. */
static wrStatus checkInputs(const wrCreepDef *d, const wrCreepage *c, char *err, size_t errSize) {
    wrStatus st = wrCreepDefValidate(d, err, errSize);
    return st != WR_OK ? st : wrCreepageValidate(c, err, errSize);
}

static wrStatus nullResult(const char *fn, char *err, size_t errSize) {
    wr_set_error(err, errSize, "%s: the result pointer is NULL", fn);
    return WR_EINVAL;
}

wrStatus wr_creep_prepare(const char *fn, wrCreepMethod m, const wrCreepDef *d, const wrCreepage *c,
                          wrCreepResult *r, wrKalkerCoeffs *k, char *err, size_t errSize) {
    if (!wr_check_cookie(d ? &d->cookie : NULL, WR_CREEP_DEF_MAGIC, "wrCreepDef",
                         "wrDefaultCreepDef", err, errSize))
        return WR_EINVAL;
    wrCreepDef dd = *d;
    dd.method = m; /* check m's fields whatever def->method says */
    wrStatus st = checkInputs(&dd, c, err, errSize);
    if (st != WR_OK) return st;
    if (!r) return nullResult(fn, err, errSize);
    return wrKalkerCoefficients(d->a / d->b, d->nu, k, err, errSize);
}

void wr_creep_linear_kernel(const wrCreepDef *d, const wrCreepage *c, const wrKalkerCoeffs *k,
                            wrCreepResult *r) {
    double ab = d->a * d->b, sab = sqrt(ab);
    /* Kalker's linear theory (wheel_rail.md) */
    r->Fx = -d->G * ab * k->c11 * c->xi;
    r->Fy = -d->G * ab * (k->c22 * c->eta + sab * k->c23 * c->phi);
    r->Mz = d->G * ab * sab * (k->c23 * c->eta - sab * k->c33 * c->phi);
    double muN = d->mu * d->N;
    r->slipFraction = muN > 0.0 ? hypot(r->Fx, r->Fy) / muN : 0.0;
    /* the linear theory does not saturate: beyond mu N its force is not physical */
    r->warnings = r->slipFraction > 1.0 ? 1u << WR_WARN_CREEP_BEYOND_FRICTION : 0u;
}

/* A grid-free law's public function: the checks and the look-up, then its kernel. */
typedef void (*gridFreeKernel)(const wrCreepDef *, const wrCreepage *, const wrKalkerCoeffs *,
                               wrCreepResult *);

static wrStatus runGridFree(const char *fn, wrCreepMethod m, gridFreeKernel kernel,
                            const wrCreepDef *d, const wrCreepage *c, wrCreepResult *r, char *err,
                            size_t errSize) {
    wrKalkerCoeffs k;
    wrStatus st = wr_creep_prepare(fn, m, d, c, r, &k, err, errSize);
    if (st != WR_OK) return st;
    kernel(d, c, &k, r);
    return WR_OK;
}

wrStatus wrCreepLinear(const wrCreepDef *d, const wrCreepage *c, wrCreepResult *r, char *err,
                       size_t errSize) {
    return runGridFree("wrCreepLinear", WR_CREEP_LINEAR, wr_creep_linear_kernel, d, c, r, err,
                       errSize);
}

void wr_creep_she_kernel(const wrCreepDef *d, const wrCreepage *c, const wrKalkerCoeffs *k,
                         wrCreepResult *r) {
    wr_creep_linear_kernel(d, c, k, r);
    /* Shen, Hedrick & Elkins (1983): saturate the resultant linear force with the cubic
     * F' = mu N (t - t^2/3 + t^3/27), t = F_lin/(mu N) <= 3, else F' = mu N */
    double muN = d->mu * d->N;
    double flin = hypot(r->Fx, r->Fy);
    r->warnings = 0u; /* saturated: nothing beyond friction */
    if (muN <= 0.0) {
        r->Fx = r->Fy = r->Mz = 0.0;
        r->slipFraction = 0.0;
        return;
    }
    double t = flin / muN;
    double fsat = t <= 3.0 ? muN * t * (1.0 - t / 3.0 + t * t / 27.0) : muN;
    /* no resultant force (all creepages zero, or eta and phi cancel in Fy): nothing saturates */
    double scale = flin > 0.0 ? fsat / flin : 1.0;
    r->Fx *= scale;
    r->Fy *= scale;
    r->Mz *= scale;
    r->slipFraction = fsat / muN;
}

wrStatus wrCreepShe(const wrCreepDef *d, const wrCreepage *c, wrCreepResult *r, char *err,
                    size_t errSize) {
    return runGridFree("wrCreepShe", WR_CREEP_SHE, wr_creep_she_kernel, d, c, r, err, errSize);
}

wrStatus wrCreepForces(const wrCreepDef *d, const wrCreepage *c, wrCreepResult *r,
                       unsigned char *slipMap, size_t slipMapSize, char *err, size_t errSize) {
    /* one check (with def->method's fields), one table look-up, then the kernel */
    wrStatus st = checkInputs(d, c, err, errSize);
    if (st != WR_OK) return st;
    if (!r) return nullResult("wrCreepForces", err, errSize);
    if (d->method == WR_CREEP_FASTSIM && slipMap) {
        st = wr_fastsim_check_map("wrCreepForces", d, slipMapSize, err, errSize);
        if (st != WR_OK) return st;
    }
    wrKalkerCoeffs k;
    st = wrKalkerCoefficients(d->a / d->b, d->nu, &k, err, errSize);
    if (st != WR_OK) return st;
    switch (d->method) {
    case WR_CREEP_LINEAR:
        wr_creep_linear_kernel(d, c, &k, r);
        break;
    case WR_CREEP_FASTSIM:
        st = wr_creep_fastsim_kernel(d, c, &k, r, slipMap, err, errSize);
        break;
    case WR_CREEP_POLACH:
        st = wr_creep_polach_kernel(d, c, &k, r, err, errSize);
        break;
    case WR_CREEP_SHE:
        wr_creep_she_kernel(d, c, &k, r);
        break;
    }
    if (st != WR_OK) return st;
    if (c->direction < 0) { /* rolling frame (-t1, -t2, n) back to (t1, t2, n) */
        r->Fx = -r->Fx;
        r->Fy = -r->Fy;
    }
    if (!isfinite(r->Fx) || !isfinite(r->Fy) || !isfinite(r->Mz)) {
        wr_set_error(err, errSize, "wrCreepForces: %s produced a non-finite force",
                     wrCreepMethodName(d->method));
        return WR_ENAN;
    }
    return WR_OK;
}
