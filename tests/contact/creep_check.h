/* creep_check.h - the creep call the creep tests share (test_creep_methods, test_fastsim,
 * test_polach, test_kalker): wrCreepForces on (d, xi, eta, phi) that must succeed and raise
 * exactly the warnings its contract gives (tests fail on a warning they do not expect,
 * CONTRIBUTING.md): none, except WR_WARN_CREEP_BEYOND_FRICTION from the linear theory when
 * its |F| exceeds mu N (slipFraction > 1, wr_creep.h); the saturating methods never warn. */
#ifndef CREEP_CHECK_H
#define CREEP_CHECK_H

#include <stdio.h>

#include "rtest.h"
#include "wr_creep.h"

/* The case of the creep tests: a = 6 mm, b = 3 mm (a/b = 2), N = 100 kN, mu = 0.3, the
 * defaults G = 82 GPa, nu = 0.28, by method m (FASTSIM's grid and bound: the defaults). */
static inline wrCreepDef creepCase(wrCreepMethod m) {
    wrCreepDef d = wrDefaultCreepDef();
    d.method = m;
    d.a = 6e-3;
    d.b = 3e-3;
    d.N = 1e5;
    d.mu = 0.3;
    return d;
}

/* The warnings a successful wrCreepForces of method m may raise with result r. */
static inline unsigned creepExpectedWarnings(wrCreepMethod m, const wrCreepResult *r) {
    return m == WR_CREEP_LINEAR && r->slipFraction > 1.0 ? 1u << WR_WARN_CREEP_BEYOND_FRICTION : 0u;
}

/* Checks what every successful creep result of a test must hold: its warnings. */
static inline void creepCheckWarnings(const wrCreepDef *d, const wrCreepResult *r) {
    unsigned want = creepExpectedWarnings(d->method, r);
    if (r->warnings != want)
        fprintf(stderr, "  %s: unexpected warnings 0x%x (expected 0x%x)\n",
                wrCreepMethodName(d->method), r->warnings, want);
    RT_CHECK(r->warnings == want);
}

/* wrCreepForces on the def and the creepage: WR_OK and only the expected warnings are
 * checked. */
static inline wrCreepResult creepForces(const wrCreepDef *d, wrCreepage c) {
    wrCreepResult r = {0, 0, 0, 0, 0};
    char err[WR_ERR_MAX] = "";
    wrStatus st = wrCreepForces(d, &c, &r, NULL, 0, err, sizeof err);
    RT_CHECK(st == WR_OK);
    if (st != WR_OK)
        fprintf(stderr, "  %s\n", err);
    else
        creepCheckWarnings(d, &r);
    return r;
}

/* creepForces at the creepage (xi, eta, phi), rolling toward +t1. */
static inline wrCreepResult creepRun(const wrCreepDef *d, double xi, double eta, double phi) {
    wrCreepage c = wrDefaultCreepage();
    c.xi = xi;
    c.eta = eta;
    c.phi = phi;
    return creepForces(d, c);
}

#endif
