/* The exact step of one axis of the Object (see ob_step.h).
 *
 * Over the step the axis is linear: with e = r - r_anchor, e' = v, v' = -kappa e - delta v + c0 + c1 tau.
 * Augmented by X = integral of e, the constant c0, phi = c1 tau and the constant c1 it is homogeneous,
 * w' = M w with w = (e, v, X, c0, phi, c1), and w(h) = exp(M h) w(0).  The square integral of v comes with
 * it: integral of v^2 = w0' G w0, G = integral over the step of exp(M' s) c c' exp(M s), c the unit vector
 * of v.  Both by Van Loan's block exponential of [[-M'h, c c' h], [0, M h]] (1978): computed for h / 2^j
 * by its Taylor series (norm <= 1) and doubled j times, G(2s) = G(s) + E(s)' G(s) E(s), E(2s) = E(s)^2,
 * so that nothing grows like exp(+M' h).  In the balanced variables e ws, v, X ws^2, c0 / ws, phi / ws,
 * c1 / ws^2 with ws = max(sqrt(kappa), 1/h) every entry of M h is h ws, h kappa / ws or h delta: a stiff or
 * fast axis is scaled as well as a free one. */
#include "ob_step.h"

#include <math.h>
#include <string.h>

static void mat_mul(int n, const double *a, const double *b, double *c) /* c = a b, n x n row-major */
{
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0.0;
            for (int k = 0; k < n; k++) s += a[i * n + k] * b[k * n + j];
            c[i * n + j] = s;
        }
}

void ob_axis_make(ob_axis *ax, double kappa, double delta, double h)
{
    const double ws = fmax(sqrt(kappa), 1.0 / h);
    double M[OB_AX][OB_AX] = {{0.0}};
    M[0][1] = h * ws;
    M[1][0] = -h * kappa / ws, M[1][1] = -h * delta, M[1][3] = h * ws, M[1][4] = h * ws;
    M[2][0] = h * ws;
    M[4][5] = h * ws;
    double norm = 0.0; /* 1-norm */
    for (int j = 0; j < OB_AX; j++) {
        double s = 0.0;
        for (int i = 0; i < OB_AX; i++) s += fabs(M[i][j]);
        norm = fmax(norm, s);
    }
    int j = 1; /* h / 2^j: |M h| / 2^j <= 1/2 and the weight 2^-j of c c' <= 1/2 */
    while (norm > 0.5 * ldexp(1.0, j) && j < 2000) j++;
    const double s = ldexp(1.0, -j);
    enum { N = 2 * OB_AX };
    double C[N * N] = {0.0}, S[N * N] = {0.0}, T[N * N] = {0.0}, U[N * N];
    for (int a = 0; a < OB_AX; a++)
        for (int b = 0; b < OB_AX; b++) {
            C[a * N + b] = -M[b][a] * s;
            C[(OB_AX + a) * N + OB_AX + b] = M[a][b] * s;
        }
    C[1 * N + OB_AX + 1] = s; /* c c' with c = e_v */
    for (int a = 0; a < N; a++) S[a * N + a] = T[a * N + a] = 1.0;
    for (int n = 1; n <= 30; n++) { /* T = C^n / n!, norm <= 1/n!: 1/23! < 1e-22 */
        mat_mul(N, T, C, U);
        double largest = 0.0;
        for (int a = 0; a < N * N; a++) T[a] = U[a] / n, S[a] += T[a], largest = fmax(largest, fabs(T[a]));
        if (largest < 1e-20) break;
    }
    double E[OB_AX * OB_AX], G[OB_AX * OB_AX], W[OB_AX * OB_AX], V[OB_AX * OB_AX];
    for (int a = 0; a < OB_AX; a++)
        for (int b = 0; b < OB_AX; b++) E[a * OB_AX + b] = S[(OB_AX + a) * N + OB_AX + b];
    for (int a = 0; a < OB_AX; a++) /* G = E' F12 */
        for (int b = 0; b < OB_AX; b++) {
            double g = 0.0;
            for (int k = 0; k < OB_AX; k++) g += E[k * OB_AX + a] * S[k * N + OB_AX + b];
            G[a * OB_AX + b] = g;
        }
    for (int d = 0; d < j; d++) {
        mat_mul(OB_AX, G, E, W); /* W = G E, V = E' W */
        for (int a = 0; a < OB_AX; a++)
            for (int b = 0; b < OB_AX; b++) {
                double v = 0.0;
                for (int k = 0; k < OB_AX; k++) v += E[k * OB_AX + a] * W[k * OB_AX + b];
                V[a * OB_AX + b] = v;
            }
        for (int a = 0; a < OB_AX * OB_AX; a++) G[a] += V[a];
        mat_mul(OB_AX, E, E, W);
        memcpy(E, W, sizeof E);
    }
    ax->valid = 1, ax->kappa = kappa, ax->delta = delta, ax->h = h, ax->ws = ws;
    memcpy(ax->E, E, sizeof E);
    memcpy(ax->G, G, sizeof G);
}

void ob_axis_apply(const ob_axis *ax, double e, double v, double c0, double c1, double out[4])
{
    const double ws = ax->ws, h = ax->h;
    const double w[OB_AX] = {e * ws, v, 0.0, c0 / ws, 0.0, c1 / (ws * ws)};
    double w1[OB_AX], vv = 0.0;
    for (int a = 0; a < OB_AX; a++) {
        double s = 0.0, q = 0.0;
        for (int b = 0; b < OB_AX; b++) s += ax->E[a][b] * w[b], q += ax->G[a][b] * w[b];
        w1[a] = s, vv += w[a] * q;
    }
    out[0] = w1[0] / ws, out[1] = w1[1], out[2] = w1[2] / (ws * ws);
    out[3] = h * fmax(vv, 0.0); /* G is positive semidefinite: a negative vv is rounding of a v that is 0 */
}

static int all_finite(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

int ob_axis_step(double kappa, double delta, double h, double e, double v, double c0, double c1, double out[4])
{
    const double in[7] = {kappa, delta, h, e, v, c0, c1};
    if (!all_finite(in, 7) || !(kappa >= 0.0 && delta >= 0.0 && h > 0.0)) return -1;
    ob_axis ax;
    ob_axis_make(&ax, kappa, delta, h);
    ob_axis_apply(&ax, e, v, c0, c1, out);
    return all_finite(out, 4) ? 0 : -1;
}
