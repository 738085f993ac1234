/* band.c - the dynamics' factorisation and triangular solves on a band numbering.
 *
 * A catenary is a line: in the reverse Cuthill-McKee numbering of pattern.c every entry of
 * the effective matrix lies within kd coordinates of the diagonal (kd = 15 on the EN 50318
 * line: messenger and contact wire side by side), and so does every entry of its factor L
 * (no fill outside the band).  So the dynamics factor it here, not with CHOLMOD:
 *   - ancf_band_factor: LDL^T of the dense band, by columns (left-looking), with the pivot
 *     test and the messages of ancf_factor.  Measured against cholmod_factorize (simplicial,
 *     up-looking) plus the copy of its L into the blocks below: about half the time
 *     (1.2-1.9 ms + ~1.2 ms before, on this shared 2-core machine);
 *   - the factor arranged in blocks B of 4 rows, with the 4 x 4 unit triangle T_B inverted
 *     and folded in, so that each sweep of a solve is, per block, one dense product:
 *       forward   y_B = T_B^-1 z_B - T_B^-1 G_B y[B-kp .. B-1]
 *       backward  x_B = T_B^-T D_B^-1 y_B - T_B^-T H_B x[B+4 .. B+3+kp]
 *     G_B = L[B, B-kp .. B-1], H_B = L[B+4 .. B+3+kp, B]^T, zero outside the band; kp = kd
 *     rounded up to even (at least 4).  The only chain from a block to the next is the
 *     product with the 4 entries solved just before (summed last, in a tree): a few cycles
 *     per row instead of a dependent sum per column.
 * An explicit inverse of a unit 4 x 4 triangle and 1/D in place of a division change the
 * result by roundoff only (the triangle's entries are the factor's multipliers, |l| < ~1 for
 * these diagonally strong matrices).  The sums run in a fixed order, so a solve gives the
 * same bits on every run and in both clones (no FMA).
 *
 * Measured (EN 50318, 9753 unknowns, 2000 solves, this 2-core machine shared with other
 * jobs): 123-168 us per solve with CHOLMOD's sweeps (ancf_solve, AMD or band order alike),
 * 86-97 us with the blocks without the inverse (the triangle's chain, ~12 cycles per row),
 * 55-59 us with it (then bound by reading the 3.1 MB of blocks). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ancf_internal.h"

#define BR 4 /* rows per block */

/* The same clones as element_batch.c: a 4-wide copy (AVX2) and the baseline, the same
 * operations (no FMA), so the same bits. */
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && defined(__linux__) &&       \
    !defined(ANCF_NO_CLONES)
#define ANCF_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ANCF_CLONES
#endif

ancfStatus ancf_band_init(const ancfMesh *m, ancfBand *b) {
    memset(b, 0, sizeof *b);
    int kd = m->bandKD;
    if (kd <= 0) return ANCF_OK;
    int kp = kd < 4 ? 4 : kd + (kd & 1);
    b->n = m->nFree;
    b->kdA = kd;
    b->kd = kp;
    b->blocks = (b->n + BR - 1) / BR;
    size_t nb = (size_t)b->blocks, np = nb * BR, per = (size_t)(BR + kp) * BR;
    b->F = calloc(nb * per, sizeof(double));
    b->B = calloc(nb * per, sizeof(double));
    b->w = calloc(np + 2 * (size_t)kp + 2 * BR, sizeof(double));
    b->LB = calloc((size_t)b->n * (size_t)(kd + 1) + 16,
                   sizeof(double)); /* + the vector reads' overrun */
    if (!b->F || !b->B || !b->w || !b->LB) {
        ancf_band_free(b);
        return ANCF_ENOMEM;
    }
    return ANCF_OK;
}

void ancf_band_free(ancfBand *b) {
    free(b->F);
    free(b->B);
    free(b->w);
    free(b->LB);
    memset(b, 0, sizeof *b);
}

/* Four doubles: GCC's vector type where there is one (the four rows of a block in one
 * register), else an array; the same operations in the same order either way. */
#if defined(__GNUC__)
typedef double v4 __attribute__((vector_size(4 * sizeof(double))));
/* the same type aligned to 8 for the loads (malloc aligns the blocks to 16, a v4 wants 32) */
typedef double v4u __attribute__((vector_size(4 * sizeof(double)), aligned(sizeof(double))));
#define V4_LOAD(p) (*(const v4u *)(p))
#define V4_SPLAT(x) ((v4){(x), (x), (x), (x)})
#endif

/* The blocks of F and B from the dense band factor LB (see ancf_band_factor). */
ANCF_CLONES
static void buildBlocks(ancfBand *b) {
    int n = b->n, kp = b->kd, kd = b->kdA, w = kd + 1, nb = b->blocks, cols = BR + kp;
    size_t per = (size_t)cols * BR;
    const double *LB = b->LB;
    for (int bi = 0; bi < nb; bi++) {
        double *f = b->F + bi * per, *g = b->B + bi * per;
        int r0 = bi * BR;
        memset(f, 0, per * sizeof(double));
        memset(g, 0, per * sizeof(double));
        /* T (unit lower, in f's first 4 columns), D (on g's diagonal), G and H */
        for (int r = 0; r < BR; r++) {
            f[r * BR + r] = 1.0;
            g[r * BR + r] = r0 + r < n ? LB[(size_t)(r0 + r) * w] : 1.0; /* padding: identity */
        }
        for (int rj = 0; rj < BR && r0 + rj < n; rj++)
            for (int ri = rj + 1; ri < BR && r0 + ri < n; ri++)
                if (ri - rj <= kd) f[rj * BR + ri] = LB[(size_t)(r0 + rj) * w + (ri - rj)];
        for (int c = 0; c < kp; c++) {
            int j = r0 - kp + c; /* G: L[r0 + r, j] */
            for (int r = 0; r < BR && j >= 0; r++)
                if (r0 + r < n && r0 + r - j <= kd)
                    f[(BR + c) * BR + r] = LB[(size_t)j * w + (r0 + r - j)];
            int i = r0 + BR + c; /* H: L[i, r0 + r] */
            for (int r = 0; r < BR && i < n; r++)
                if (i - (r0 + r) <= kd)
                    g[(BR + c) * BR + r] = LB[(size_t)(r0 + r) * w + (i - r0 - r)];
        }
        /* then U = T^-1 (unit lower); F = [U | -U G]; B = [U^T D^-1 | -U^T H].  U and U^T
         * column-major (Uc[k][r] = U[r][k], Vc[k][r] = U[k][r]) so that the products run over
         * the 4 rows in the innermost loop (vectorised) */
        double T[BR][BR], U[BR][BR], Dinv[BR];
        double Uc[BR][BR], Vc[BR][BR];
        for (int r = 0; r < BR; r++) {
            Dinv[r] = 1.0 / g[r * BR + r];
            for (int c = 0; c < BR; c++)
                T[r][c] = f[c * BR + r];
        }
        for (int c = 0; c < BR; c++) /* T U = I, column c */
            for (int r = 0; r < BR; r++) {
                double s = r == c ? 1.0 : 0.0;
                for (int k = 0; k < r; k++)
                    s -= T[r][k] * U[k][c];
                U[r][c] = s;
            }
        for (int k = 0; k < BR; k++)
            for (int r = 0; r < BR; r++) {
                Uc[k][r] = U[r][k];
                Vc[k][r] = U[k][r];
            }
        for (int c = 0; c < kp; c++) {
            double *fc = f + (BR + c) * BR, *gc = g + (BR + c) * BR, s[BR] = {0, 0, 0, 0},
                   t[BR] = {0, 0, 0, 0};
            for (int k = 0; k < BR; k++) {
                double x = fc[k], y = gc[k];
                for (int r = 0; r < BR; r++) {
                    s[r] += Uc[k][r] * x;
                    t[r] += Vc[k][r] * y;
                }
            }
            for (int r = 0; r < BR; r++) {
                fc[r] = -s[r];
                gc[r] = -t[r];
            }
        }
        for (int c = 0; c < BR; c++)
            for (int r = 0; r < BR; r++) {
                f[c * BR + r] = U[r][c];
                g[c * BR + r] = U[c][r] * Dinv[c];
            }
    }
}

/* LDL^T of the dense band LB (n columns of kd + 1: A's lower band in, L and D out) by
 * columns (left-looking): column j minus the columns k = j-kd .. j-1 that reach row j, each
 * scaled by L[j, k] D_k, k ascending for every entry; then the pivot test of ancf_factor.
 * Returns -1, or the failed column j (its pivot left in LB[j (kd+1)], its diagonal entry of A
 * in cs[0]).  cs: kd + 1 scratch.  With GCC and kd <= 15 the column is kept in four vector
 * registers and each column k is subtracted from all its entries at once, the entries it
 * does not reach masked to +0 (x - +0 is x: the same bits as the entry-by-entry loop). */
ANCF_CLONES
static int factorColumns(int n, int kd, double *restrict LB, double *restrict cs) {
    int w = kd + 1;
    for (int j = 0; j < n; j++) {
        double *cj = LB + (size_t)j * w, ajj = cj[0];
        int k0 = j - kd < 0 ? 0 : j - kd;
#if defined(__GNUC__)
        if (w <= 16) {
            typedef long long v4i __attribute__((vector_size(4 * sizeof(long long))));
            v4 acc[4];
            for (int q = 0; q < 4; q++)
                acc[q] = V4_LOAD(cj + 4 * q); /* lanes >= w: not written back */
            for (int k = k0; k < j; k++) {
                const double *ck = LB + (size_t)k * w + (j - k); /* L[j.., k] */
                double c = ck[0] * LB[(size_t)k * w];            /* L[j, k] D_k */
                long long len = w - (j - k);                     /* entries column k reaches */
                for (int q = 0; q < 4; q++) {
                    v4i lane = {4 * q, 4 * q + 1, 4 * q + 2, 4 * q + 3};
                    v4i in = lane < (v4i){len, len, len, len};
                    v4 pr = V4_LOAD(ck + 4 * q) * V4_SPLAT(c);
                    acc[q] -= (v4)((v4i)pr & in);
                }
            }
            for (int i = 0; i < w; i++)
                cj[i] = acc[i / 4][i % 4];
        } else
#endif
        {
            for (int k = k0; k < j; k++)
                cs[k - (j - kd)] = LB[(size_t)k * w + (j - k)] * LB[(size_t)k * w];
            for (int i = 0; i < w; i++) { /* one chain per entry: the chains overlap */
                double x = cj[i];
                int k1 = j - kd + i > k0 ? j - kd + i : k0;
                for (int k = k1; k < j; k++)
                    x -= LB[(size_t)k * w + (j - k) + i] * cs[k - (j - kd)];
                cj[i] = x;
            }
        }
        double d = cj[0];
        if (!(d > ANCF_PIVOT_TOL * fabs(ajj)) || !(ajj > 0.0)) {
            cs[0] = ajj;
            return j;
        }
        double id = 1.0 / d;
        for (int i = 1; i < w; i++)
            cj[i] *= id;
    }
    return -1;
}

ancfStatus ancf_band_factor(const ancfMesh *m, const double *Ax, ancfBand *b, const char *who,
                            char *err, size_t errSize) {
    int n = b->n, kd = b->kdA, w = kd + 1;
    double *LB = b->LB;
    /* A's upper triangle by columns (c, rows r <= c) into the lower band by columns: entry
     * (c, r) at LB[r w + (c - r)] */
    const int *Ap = m->A->p, *Ai = m->A->i;
    memset(LB, 0, (size_t)n * (size_t)w * sizeof(double));
    for (int c = 0; c < n; c++)
        for (int p = Ap[c]; p < Ap[c + 1]; p++) {
            if (!isfinite(Ax[p])) {
                ancf_set_error(err, errSize, "%s: the system matrix has a non-finite entry", who);
                return ANCF_ENAN;
            }
            LB[(size_t)Ai[p] * w + (c - Ai[p])] = Ax[p];
        }
    int bad = factorColumns(n, kd, LB, b->w);
    if (bad >= 0) {
        ancf_pivot_error(m, bad, 1, LB[(size_t)bad * w], b->w[0], who, err, errSize);
        return ANCF_ESINGULAR;
    }
    buildBlocks(b);
    return ANCF_OK;
}

/* out = P [own; win] for one block: P is 4 x (4 + kp) column-major, own the block's 4
 * right-hand entries, win the kp solved entries it couples to; the 4 of them at near are the
 * block solved just before, given in *prevp as well (GCC: kept in a register, not passed
 * through a store and a load), which receives this block's result.  Those 4 are summed last, in a
 * tree, so that the chain from a block to the next is short; the rest first, in two partial sums
 * (even and odd columns).  out may be own (everything is read before out is written). */
#if defined(__GNUC__)
static inline void blockProduct(const double *restrict P, const double *own,
                                const double *restrict win, int kp, int near, v4 *prevp,
                                double *out) {
    v4 prev = *prevp;
    const double *Pw = P + BR * BR, *Pn = Pw + near * BR;
    int far0 = near == 0 ? 4 : 0, far1 = far0 + kp - 4;
    v4 s = V4_LOAD(P) * V4_SPLAT(own[0]) + V4_LOAD(P + BR) * V4_SPLAT(own[1]);
    v4 t = V4_LOAD(P + 2 * BR) * V4_SPLAT(own[2]) + V4_LOAD(P + 3 * BR) * V4_SPLAT(own[3]);
    for (int c = far0; c < far1; c += 2) {
        s += V4_LOAD(Pw + c * BR) * V4_SPLAT(win[c]);
        t += V4_LOAD(Pw + (c + 1) * BR) * V4_SPLAT(win[c + 1]);
    }
    v4 u = (s + t) +
           ((V4_LOAD(Pn) * V4_SPLAT(prev[0]) + V4_LOAD(Pn + BR) * V4_SPLAT(prev[1])) +
            (V4_LOAD(Pn + 2 * BR) * V4_SPLAT(prev[2]) + V4_LOAD(Pn + 3 * BR) * V4_SPLAT(prev[3])));
    for (int r = 0; r < BR; r++)
        out[r] = u[r];
    *prevp = u;
}
#else
static inline void blockProduct(const double *restrict P, const double *own,
                                const double *restrict win, int kp, int near, double *out) {
    const double *Pw = P + BR * BR, *Pn = Pw + near * BR, *yn = win + near;
    int far0 = near == 0 ? 4 : 0, far1 = far0 + kp - 4;
    double res[BR];
    for (int r = 0; r < BR; r++) {
        double s = P[r] * own[0] + P[BR + r] * own[1];
        double t = P[2 * BR + r] * own[2] + P[3 * BR + r] * own[3];
        for (int c = far0; c < far1; c += 2) {
            s += Pw[c * BR + r] * win[c];
            t += Pw[(c + 1) * BR + r] * win[c + 1];
        }
        res[r] = (s + t) + ((Pn[r] * yn[0] + Pn[BR + r] * yn[1]) +
                            (Pn[2 * BR + r] * yn[2] + Pn[3 * BR + r] * yn[3]));
    }
    for (int r = 0; r < BR; r++)
        out[r] = res[r];
}
#endif

ANCF_CLONES
static void sweeps(int blocks, int kp, const double *restrict F, const double *restrict B,
                   double *restrict y) {
    /* y: kp zeros, the blocks' rows, kp + BR zeros (so that no product needs a bound) */
    double *restrict yb = y + kp;
    size_t per = (size_t)(BR + kp) * BR;
#if defined(__GNUC__)
    v4 prev = V4_SPLAT(0.0);            /* the zeros before the first block */
    for (int bi = 0; bi < blocks; bi++) /* L y = z */
        blockProduct(F + bi * per, yb + bi * BR, yb + bi * BR - kp, kp, kp - 4, &prev,
                     yb + bi * BR);
    prev = V4_SPLAT(0.0);                    /* ... after the last */
    for (int bi = blocks - 1; bi >= 0; bi--) /* D L^T x = y */
        blockProduct(B + bi * per, yb + bi * BR, yb + bi * BR + BR, kp, 0, &prev, yb + bi * BR);
#else
    for (int bi = 0; bi < blocks; bi++)
        blockProduct(F + bi * per, yb + bi * BR, yb + bi * BR - kp, kp, kp - 4, yb + bi * BR);
    for (int bi = blocks - 1; bi >= 0; bi--)
        blockProduct(B + bi * per, yb + bi * BR, yb + bi * BR + BR, kp, 0, yb + bi * BR);
#endif
}

void ancf_band_solve(const ancfBand *b, const double *rhs, double *x) {
    int n = b->n, kp = b->kd;
    size_t np = (size_t)b->blocks * BR;
    double *y = b->w;
    memset(y, 0, (size_t)kp * sizeof(double));
    memcpy(y + kp, rhs, (size_t)n * sizeof(double));
    memset(y + kp + n, 0, (np - (size_t)n + (size_t)kp + BR) * sizeof(double));
    sweeps(b->blocks, kp, b->F, b->B, y);
    memcpy(x, y + kp, (size_t)n * sizeof(double));
}
