/* The stiff integrator: the L-stable, stiffly accurate SDIRK method of order 4
 * with embedded order 3 of Hairer & Wanner (Solving ODEs II, Table IV.6.5),
 * with simplified Newton iterations on one factorisation of I - h gamma J.
 *
 * Everything it carries between calls lives in fp_work (step size, Jacobian,
 * LU factors, Newton rate, predictor), so a communication step continues the
 * previous one and saving the work struct saves the whole integrator.
 *
 * Newton matrix: J's blocks d qdot/dv, d vdot/dq, d vdot/dv come from the
 * complex-step Jacobian; d qdot/dq (the slow kinematic terms R [w]x, of size
 * |w|) is left out, which keeps the iteration convergent and lets
 *   M = [[I, -hg Jqv], [-hg Jvq, I - hg Jvv]]
 * be solved through its 36 x 36 Schur complement S = I - hg Jvv - hg^2 Jvq Jqv.
 */
#ifdef FP_DEBUG
#include <stdio.h>
#endif
static const double SD_G = 0.25;
static const double SD_A[5][5] = {
    {0.25, 0, 0, 0, 0},
    {0.5, 0.25, 0, 0, 0},
    {17.0 / 50.0, -1.0 / 25.0, 0.25, 0, 0},
    {371.0 / 1360.0, -137.0 / 2720.0, 15.0 / 544.0, 0.25, 0},
    {25.0 / 24.0, -49.0 / 48.0, 125.0 / 16.0, -85.0 / 12.0, 0.25},
};
/* b - b_hat, with b the last row of A and b_hat = (59/48, -17/96, 225/32, -85/12, 0) */
static const double SD_E[5] = {-3.0 / 16.0, -27.0 / 32.0, 25.0 / 32.0, 0.0, 0.25};

enum { FP_OK = 0, FP_ERR_STEP_TOO_SMALL = -1, FP_ERR_NONFINITE = -2, FP_ERR_TOO_MANY_STEPS = -3, FP_ERR_TIME = -4 };

/* Internal steps (accepted or not) one communication step may take before it is refused. */
#define FP_MAX_STEPS 20000

EXPORT void fp_jacobian(const fp_params *p, const double *x, const double *u, double *J);

static void sd_jacobian(const fp_params *p, fp_work *w, const double *x, const double *u)
{
    double *J = w->J;
    memcpy(w->x_jac, x, sizeof w->x_jac);
    memcpy(w->u_jac, u, sizeof w->u_jac);
    fp_jacobian(p, x, u, J);
    double (*Jvq)[NX] = (double (*)[NX])(J + NQ * NX);  /* rows of vdot; columns q then v */
    for (int i = 0; i < NV; i++)
        for (int k = 0; k < NV; k++) w->Jvv[i][k] = Jvq[i][NQ + k];
    int n = 0;
    for (int i = 0; i < NV; i++) {
        w->vq_start[i] = n;
        for (int m = 0; m < NQ; m++)
            if (Jvq[i][m] != 0.0) w->vq_col[n] = m, w->vq_val[n++] = Jvq[i][m];
    }
    w->vq_start[NV] = n;
    n = 0;
    for (int m = 0; m < NQ; m++) {
        w->qv_start[m] = n;
        for (int k = 0; k < NV; k++)
            if (J[m * NX + NQ + k] != 0.0) w->qv_col[n] = k, w->qv_val[n++] = J[m * NX + NQ + k];
    }
    w->qv_start[NQ] = n;
    for (int i = 0; i < NV; i++) {
        double *Pi = w->P[i];
        for (int k = 0; k < NV; k++) Pi[k] = 0.0;
        for (int a = w->vq_start[i]; a < w->vq_start[i + 1]; a++) {
            const int m = w->vq_col[a];
            for (int b = w->qv_start[m]; b < w->qv_start[m + 1]; b++) Pi[w->qv_col[b]] += w->vq_val[a] * w->qv_val[b];
        }
    }
    w->have_jac = 1;
    w->jac_stale = 0;
    w->h_lu = 0.0;
    w->n_jac++;
    w->n_rhs += NX;
}

static int sd_factor(fp_work *w, double h)
{
    double hg = h * SD_G;
    for (int i = 0; i < NV; i++)
        for (int k = 0; k < NV; k++) w->S[i][k] = (i == k) - hg * w->Jvv[i][k] - hg * hg * w->P[i][k];
    for (int c = 0; c < NV; c++) { /* LU with partial pivoting */
        int piv = c;
        for (int i = c + 1; i < NV; i++)
            if (fabs(w->S[i][c]) > fabs(w->S[piv][c])) piv = i;
        w->piv[c] = piv;
        if (w->S[piv][c] == 0.0) return -1;
        if (piv != c)
            for (int k = 0; k < NV; k++) {
                double t = w->S[c][k];
                w->S[c][k] = w->S[piv][k];
                w->S[piv][k] = t;
            }
        double inv = 1.0 / w->S[c][c];
        for (int i = c + 1; i < NV; i++) {
            double f = (w->S[i][c] *= inv);
            if (f != 0.0)
                for (int k = c + 1; k < NV; k++) w->S[i][k] -= f * w->S[c][k];
        }
    }
    w->h_lu = h;
    w->n_lu++;
    return 0;
}

/* Solve M d = r in place (r = [rq; rv]). */
static void sd_solve(const fp_work *w, double *r)
{
    double hg = w->h_lu * SD_G, *rq = r, *rv = r + NQ;
    for (int i = 0; i < NV; i++) {
        double s = 0.0;
        for (int a = w->vq_start[i]; a < w->vq_start[i + 1]; a++) s += w->vq_val[a] * rq[w->vq_col[a]];
        rv[i] += hg * s;
    }
    for (int c = 0; c < NV; c++) { /* the factorisation swapped whole rows: permute first */
        int piv = w->piv[c];
        double t = rv[c];
        rv[c] = rv[piv];
        rv[piv] = t;
    }
    for (int c = 0; c < NV; c++)
        for (int i = c + 1; i < NV; i++) rv[i] -= w->S[i][c] * rv[c];
    for (int c = NV - 1; c >= 0; c--) {
        double s = rv[c];
        for (int k = c + 1; k < NV; k++) s -= w->S[c][k] * rv[k];
        rv[c] = s / w->S[c][c];
    }
    for (int m = 0; m < NQ; m++) {
        double s = 0.0;
        for (int b = w->qv_start[m]; b < w->qv_start[m + 1]; b++) s += w->qv_val[b] * rv[w->qv_col[b]];
        rq[m] += hg * s;
    }
}

static double sd_norm(const double *d, const double *sc)
{
    double s = 0.0;
    for (int i = 0; i < NX; i++) s += (d[i] / sc[i]) * (d[i] / sc[i]);
    s = sqrt(s / NX);
    return isfinite(s) ? s : INFINITY;
}

/* Symmetric re-orthonormalisation R <- R (3 I - R^T R) / 2 of every link. */
static void sd_orthonormalise(double *x)
{
    for (int b = 0; b < NB; b++) {
        double *R = x + X_ROT(b), RtR[9], Rn[9];
        mtm_r(R, R, RtR);
        for (int i = 0; i < 3; i++)
            for (int k = 0; k < 3; k++) {
                double s = 0.0;
                for (int m = 0; m < 3; m++) s += R[3 * i + m] * (1.5 * (m == k) - 0.5 * RtR[3 * m + k]);
                Rn[3 * i + k] = s;
            }
        memcpy(R, Rn, sizeof Rn);
    }
}

/* Stage abscissae c_i = sum_j a_ij: the times t + c_i h of the stages. */
static const double SD_C[5] = {0.25, 0.75, 11.0 / 20.0, 0.5, 1.0};

/* One step of size h from (x, quad) with the inputs u0 at its start and their
 * derivative du (NULL: held).  Returns 1 accepted, 0 rejected (h_new says how
 * to retry), -1 Newton failure (no step size proposal). */
static int sd_step(const fp_params *p, fp_work *w, const double *x, const double *quad, const double *u0,
                   const double *du, double h, double *x_new, double *quad_new, double *h_new)
{
    static const double uround = 2.2e-16;
    const double rtol = p->rtol, atol = p->atol;
    const double fnewt = fmax(10.0 * uround / rtol, fmin(0.03, sqrt(rtol)));
    double k[5][NX], kq[5][NQUAD], sc[NX], s[NX], Y[NX], f[NX], d[NX], u[NU];
    aux_r aux;
    double theta_max = 0.0;

    if (w->h_lu != h && sd_factor(w, h) != 0) return -1;
    for (int i = 0; i < NX; i++) sc[i] = atol + rtol * fabs(x[i]);

    for (int st = 0; st < 5; st++) {
        for (int i = 0; i < NU; i++) u[i] = du ? u0[i] + du[i] * SD_C[st] * h : u0[i];
        for (int i = 0; i < NX; i++) {
            double acc = 0.0;
            for (int j = 0; j < st; j++) acc += SD_A[st][j] * k[j][i];
            s[i] = x[i] + h * acc;
            const double kp = w->have_k ? w->k_prev[st][i] : (st > 0 ? k[st - 1][i] : 0.0);
            Y[i] = s[i] + h * SD_G * kp;
        }
        /* first-iteration rate: the last one seen, but never trusted below 1e-2 */
        double dn_old = 0.0, eta = pow(fmax(w->eta, 1e-2), 0.8);
        int converged = 0;
        for (int it = 0; it < 8; it++) {
            finger_rhs_r(p, Y, u, f, kq[st], &aux);
            w->n_rhs++;
            for (int i = 0; i < NX; i++) d[i] = s[i] + h * SD_G * f[i] - Y[i];
            sd_solve(w, d);
            for (int i = 0; i < NX; i++) Y[i] += d[i];
            double dn = sd_norm(d, sc);
#ifdef FP_DEBUG
            fprintf(stderr, "h=%g st=%d it=%d dn=%g eta=%g\n", h, st, it, dn, eta);
#endif
            if (!isfinite(dn)) return -1;
            if (it > 0) {
                double theta = dn / dn_old;
                if (theta >= 0.99) return -1;
                theta_max = fmax(theta_max, theta);
                eta = theta / (1.0 - theta);
            }
            if (eta * dn <= fnewt || dn == 0.0) {
                converged = 1;
                break;
            }
            dn_old = dn;
        }
        if (!converged) return -1;
        w->eta = eta;
        for (int i = 0; i < NX; i++) k[st][i] = (Y[i] - s[i]) / (h * SD_G);
    }

    /* error estimate, filtered through M^-1 to damp the stiff components */
    for (int i = 0; i < NX; i++) {
        double e = 0.0;
        for (int st = 0; st < 5; st++) e += SD_E[st] * k[st][i];
        d[i] = h * e;
        sc[i] = atol + rtol * fmax(fabs(x[i]), fabs(Y[i]));
    }
    sd_solve(w, d);
    double err = sd_norm(d, sc);
    double fac = 0.9 * pow(fmax(err, 1e-10), -0.25);
    if (err > 1.0) {
        *h_new = h * fmax(0.2, fmin(1.0, fac));
        w->n_reject++;
        return 0;
    }
    *h_new = h * fmax(0.2, fmin(4.0, fac));
    memcpy(x_new, Y, sizeof Y);
    sd_orthonormalise(x_new);
    for (int q = 0; q < NQUAD; q++) {
        double acc = 0.0;
        for (int st = 0; st < 5; st++) acc += SD_A[4][st] * kq[st][q];
        quad_new[q] = quad[q] + h * acc;
    }
    memcpy(w->k_prev, k, sizeof k);
    w->have_k = 1;
    if (theta_max > 0.1) w->jac_stale = 1;
    w->n_steps++;
    return 1;
}

EXPORT void fp_reset_work(fp_work *w) { memset(w, 0, sizeof *w); }

/* What fp_advance needs to undo a refused communication step: everything of
 * the work but its matrices, which sd_rebuild recomputes from x_jac, u_jac, h_lu. */
typedef struct {
    double h, h_lu, eta, k_prev[5][NX], x_jac[NX], u_jac[NU];
    int have_jac, jac_stale, have_k;
    long n_steps, n_reject, n_newton_fail, n_jac, n_lu, n_rhs;
} sd_carried;

static void sd_save(const fp_work *w, sd_carried *c)
{
    c->h = w->h, c->h_lu = w->h_lu, c->eta = w->eta;
    memcpy(c->k_prev, w->k_prev, sizeof c->k_prev);
    memcpy(c->x_jac, w->x_jac, sizeof c->x_jac);
    memcpy(c->u_jac, w->u_jac, sizeof c->u_jac);
    c->have_jac = w->have_jac, c->jac_stale = w->jac_stale, c->have_k = w->have_k;
    c->n_steps = w->n_steps, c->n_reject = w->n_reject, c->n_newton_fail = w->n_newton_fail;
    c->n_jac = w->n_jac, c->n_lu = w->n_lu, c->n_rhs = w->n_rhs;
}

static void sd_load(fp_work *w, const sd_carried *c)
{
    w->h = c->h, w->h_lu = c->h_lu, w->eta = c->eta;
    memcpy(w->k_prev, c->k_prev, sizeof c->k_prev);
    memcpy(w->x_jac, c->x_jac, sizeof c->x_jac);
    memcpy(w->u_jac, c->u_jac, sizeof c->u_jac);
    w->have_jac = c->have_jac, w->jac_stale = c->jac_stale, w->have_k = c->have_k;
    w->n_steps = c->n_steps, w->n_reject = c->n_reject, w->n_newton_fail = c->n_newton_fail;
    w->n_jac = c->n_jac, w->n_lu = c->n_lu, w->n_rhs = c->n_rhs;
}

/* Give w the carried part c and recompute its matrices from it: the Jacobian at
 * (x_jac, u_jac) if it had one, factorised at h_lu if it was.  The computations
 * are those that made them, so the result is the same bit for bit.  0, or -1
 * when the Newton matrix is singular. */
static int sd_rebuild(const fp_params *p, fp_work *w, const sd_carried *c, int jacobian, int factors)
{
    if (c->have_jac && jacobian) sd_jacobian(p, w, c->x_jac, c->u_jac);
    int status = (c->have_jac && c->h_lu > 0.0 && (jacobian || factors)) ? sd_factor(w, c->h_lu) : 0;
    sd_load(w, c);
    return status;
}

/* Advance (x, quad) from t over a communication step H with the inputs
 * u + du (tau - t) (du NULL: u held) and write the outputs at t + H into out
 * (if not NULL).  On failure x, quad, out and the whole integrator work (step
 * size, predictor, Jacobian, factors, counters) are left as they were. */
EXPORT void fp_outputs(const fp_params *p, const double *x, const double *quad, const double *u, double *out);

EXPORT int fp_advance(const fp_params *p, fp_work *w, double *x, double *quad, double t, double H,
                      const double *u, const double *du, double *out)
{
    double xa[NX], qa[NQUAD], xb[NX], qb[NQUAD], ua[NU];
    if (!(fabs(t) <= FP_T_MAX && fabs(t + H) <= FP_T_MAX)) return FP_ERR_TIME;
    sd_carried before;
    sd_save(w, &before);
    memcpy(xa, x, sizeof xa);
    memcpy(qa, quad, sizeof qa);
    const double h_min = 1e-12 * fmax(1.0, fabs(t));
    double remaining = H;
    int status = FP_OK;
    if (w->h <= 0.0) w->h = fmin(1e-4, H);
    int jac_here = 0; /* the Jacobian was taken at xa */
    for (long attempts = 0; remaining > 0.0; attempts++) {
        if (attempts >= FP_MAX_STEPS) {
            status = FP_ERR_TOO_MANY_STEPS;
            break;
        }
        double h_want = fmin(w->h, p->h_max);
        double n = ceil(remaining / h_want * (1.0 - 1e-12));
        double h = n <= 1.0 ? remaining : remaining / n;
        for (int i = 0; i < NU; i++) ua[i] = du ? u[i] + du[i] * (H - remaining) : u[i];
        if (!w->have_jac || w->jac_stale) {
            sd_jacobian(p, w, xa, ua);
            jac_here = 1;
        }
        double h_new;
        int r = sd_step(p, w, xa, qa, ua, du, h, xb, qb, &h_new);
        if (r == 1) {
            memcpy(xa, xb, sizeof xa);
            memcpy(qa, qb, sizeof qa);
            remaining = n <= 1.0 ? 0.0 : remaining - h;
            /* a step cut short by the end of the interval says nothing against the longer one planned */
            w->h = (h < h_want && h_new > h) ? fmax(h_new, h_want) : h_new;
            jac_here = 0;
        } else if (r == 0) {
            w->h = h_new;
        } else { /* Newton failed: a fresh Jacobian first, then smaller steps */
            w->n_newton_fail++;
            w->have_k = 0;
            w->jac_stale = 1;
            w->h = jac_here ? 0.5 * h : h;
        }
        if (w->h < h_min) {
            status = FP_ERR_STEP_TOO_SMALL;
            break;
        }
    }
    for (int i = 0; i < NX && status == FP_OK; i++)
        if (!isfinite(xa[i])) status = FP_ERR_NONFINITE;
    if (status != FP_OK) {
        sd_rebuild(p, w, &before, w->n_jac != before.n_jac, w->n_lu != before.n_lu);
        return status;
    }
    memcpy(x, xa, sizeof xa);
    memcpy(quad, qa, sizeof qa);
    if (out) {
        for (int i = 0; i < NU; i++) ua[i] = du ? u[i] + du[i] * H : u[i];
        fp_outputs(p, x, quad, ua, out);
    }
    return FP_OK;
}

EXPORT int fp_max_steps(void) { return FP_MAX_STEPS; }

EXPORT double fp_time_limit(void) { return FP_T_MAX; }

EXPORT void fp_stats(const fp_work *w, long *out)
{
    out[0] = w->n_steps, out[1] = w->n_reject, out[2] = w->n_newton_fail;
    out[3] = w->n_jac, out[4] = w->n_lu, out[5] = w->n_rhs;
}
