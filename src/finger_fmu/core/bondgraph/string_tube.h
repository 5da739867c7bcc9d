/* String-tube pair of joint pair i (paper Fig. 4, eq. 3): two strings, each
 *   1_thetaA -- TF r_A -- 0 -- TF r_P -- 1_thetaP,   0 bonded to C:K_S and R:R_S.
 * String s (sigma = +1, -1: the two sides of the pulleys) has the extension
 *   e = sigma (r_A (theta_A - theta_A0) - c r_P (theta_P - theta_P0))
 * (c = +1 like, -1 unlike), tension F = K_S e + R_S de/dt, and gives the
 * joint torques -sigma r_A F (active) and +sigma c r_P F (passive).
 * With inextensible strings theta_P_dot / theta_A_dot = c r_A / r_P (eq. 3).
 */
static void FN(string_tube)(const fp_params *p, int i,
                            SCALAR theta_A, SCALAR theta_P, SCALAR theta_dot_A, SCALAR theta_dot_P,
                            SCALAR *e, SCALAR *F, SCALAR *tau_A, SCALAR *tau_P, SCALAR *P_diss, SCALAR *V)
{
    *tau_A = 0.0;
    *tau_P = 0.0;
    *P_diss = 0.0;
    *V = 0.0;
    for (int s = 0; s < 2; s++) {
        double sigma = s == 0 ? 1.0 : -1.0;
        double rA = p->r_A[i][s], rP = p->c[i] * p->r_P[i][s];
        SCALAR es = sigma * (rA * (theta_A - p->theta0[i]) - rP * (theta_P - p->theta0[NPAIR + i]));
        SCALAR es_dot = sigma * (rA * theta_dot_A - rP * theta_dot_P);
        e[s] = es;
        F[s] = p->K_S[i][s] * es + p->R_S[i][s] * es_dot;
        *tau_A -= sigma * rA * F[s];
        *tau_P += sigma * rP * F[s];
        *P_diss += p->R_S[i][s] * es_dot * es_dot;
        *V += 0.5 * p->K_S[i][s] * es * es;
    }
}
