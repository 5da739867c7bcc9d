/* The tube of a string-tube: capstan friction between the string and its tube, an R element
 * between the string (its tension F at the active side) and the passive pulley (tension F_P):
 *   F_P = F exp(-mu theta_w tanh(v / v_eps) tanh(F / eps_F)),     P_fric = (F - F_P) v >= 0,
 * with v (m/s) the string's speed in the tube towards the active end (its pull-in at the passive
 * pulley).  Pulled towards the active finger (v > 0) the tension falls along the tube,
 * F_P = F e^(-mu theta_w); driven back (v < 0) it rises, F_P = F e^(+mu theta_w).  The slip is
 * regularised over v_eps (no stick state: below v_eps friction fades, so a standing string creeps
 * rather than sticks) and the sign of F over eps_F (friction acts on |F|: a two-way string pushed
 * through the tube also loses force).  Both tanh factors have the signs of v and F, so P_fric >= 0.
 * The wrap angle is the tube's bend plus the pulley wrap, growing with the active joint's excursion d:
 *   theta_w = wrap + dwrap (sqrt(d^2 + 1e-6) - 1e-3)     (|d| rounded over 1 mrad).
 *
 * Needs: SCALAR, FN(name) and SMATH(f) (finger_core.c).
 */
static void FN(capstan_tube)(double mu, double wrap, double dwrap, double v_eps, double eps_F, SCALAR d, SCALAR F,
                             SCALAR v, SCALAR *F_P, SCALAR *P_fric)
{
    if (mu == 0.0) {
        *F_P = F;
        *P_fric = 0.0;
        return;
    }
    SCALAR theta_w = wrap + dwrap * (SMATH(sqrt)(d * d + 1e-6) - 1e-3);
    *F_P = F * SMATH(exp)(-mu * theta_w * SMATH(tanh)(v / v_eps) * SMATH(tanh)(F / eps_F));
    *P_fric = (F - *F_P) * v;
}
