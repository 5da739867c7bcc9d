/* End stops of a joint: a unilateral C:k_stop, R:R_stop pair (unilateral_cr.h) on the 1-junction of the
 * joint rate, engaged beyond theta_max (penetration d = theta - theta_max) or theta_min
 * (d = theta_min - theta), with the damping faded in over the first milliradian.  Its torque about the
 * joint axis on the child is -f (upper stop) or +f (lower stop).
 *
 * Needs: SCALAR and FN(name) (finger_core.c), unilateral_cr.h.
 */
static void FN(end_stop)(double theta_min, double theta_max, double k, double R, SCALAR theta, SCALAR theta_dot,
                         SCALAR *tau, SCALAR *V, SCALAR *P_diss)
{
    SCALAR f_up, V_up, P_up, f_lo, V_lo, P_lo;
    FN(unilateral_cr)(k, R, 1e-3, theta - theta_max, theta_dot, &f_up, &V_up, &P_up);
    FN(unilateral_cr)(k, R, 1e-3, theta_min - theta, -theta_dot, &f_lo, &V_lo, &P_lo);
    *tau = f_lo - f_up;
    *V = V_up + V_lo;
    *P_diss = P_up + P_lo;
}
