/* String-tube pair of joint pair i (paper Fig. 4, eq. 3): two strings, each
 *   1_thetaA -- TF r_A -- 0 [C:K_S, R:R_S: string_element.h] -- R:tube [capstan_tube.h] -- TF r_P -- 1_thetaP.
 * String s (sigma = +1, -1: the two sides of the pulleys) has the extension
 *   e = sigma (r_A (theta_A - theta_A0) - c r_P (theta_P - theta_P0))
 * (c = +1 like, -1 unlike), tension F at the active end and F_P at the passive end (F_P = F without
 * tube friction), and gives the joint torques -sigma r_A F (active) and +sigma c r_P F_P (passive).
 * With inextensible, taut strings and no friction theta_P_dot / theta_A_dot = c r_A / r_P (eq. 3).
 * Power: -tau_A theta_A_dot - tau_P theta_P_dot = F de/dt + (F - F_P) v, the string's C and R plus the
 * tube's friction, with v = sigma c r_P theta_P_dot the string's speed in the tube towards the active end.
 *
 * Needs: SCALAR and FN(name) (finger_core.c), finger_types.h (fp_params, NPAIR), string_element.h,
 * capstan_tube.h.
 */
static void FN(string_tube)(const fp_params *p, int i, SCALAR theta_A, SCALAR theta_P, SCALAR theta_dot_A,
                            SCALAR theta_dot_P, SCALAR *e, SCALAR *F, SCALAR *F_P, SCALAR *tau_A, SCALAR *tau_P,
                            SCALAR *P_diss, SCALAR *P_fric, SCALAR *V)
{
    *tau_A = 0.0;
    *tau_P = 0.0;
    *P_diss = 0.0;
    *P_fric = 0.0;
    *V = 0.0;
    for (int s = 0; s < 2; s++) {
        double sigma = s == 0 ? 1.0 : -1.0;
        double rA = p->r_A[i][s], rP = p->c[i] * p->r_P[i][s];
        SCALAR d_A = theta_A - p->theta0[i];
        SCALAR es = sigma * (rA * d_A - rP * (theta_P - p->theta0[NPAIR + i]));
        SCALAR es_dot = sigma * (rA * theta_dot_A - rP * theta_dot_P);
        SCALAR Vs, Ps, Pf;
        e[s] = es;
        FN(string_element)(p->K_S[i][s], p->R_S[i][s], p->T0_S[i][s], p->one_way[i][s] != 0.0, p->eps_F, es, es_dot,
                           &F[s], &Vs, &Ps);
        FN(capstan_tube)(p->mu_S[i][s], p->wrap_S[i][s], p->dwrap_S[i][s], p->v_eps, p->eps_F, d_A, F[s],
                         sigma * rP * theta_dot_P, &F_P[s], &Pf);
        *tau_A -= sigma * rA * F[s];
        *tau_P += sigma * rP * F_P[s];
        *P_diss += Ps + Pf;
        *P_fric += Pf;
        *V += Vs;
    }
}
