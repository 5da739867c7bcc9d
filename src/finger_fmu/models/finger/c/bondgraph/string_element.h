/* The string of a string-tube: C:K_S and R:R_S on one 0-junction (paper Fig. 4),
 * with a pretension T0 and, optionally, one-way (a string pulls, never pushes).
 * On the extension e (m) and its rate de/dt (m/s), with f_C = T0 + K_S e:
 *   two-way (the paper's):  F = f_C + R_S de/dt,        V = T0 e + K_S e^2 / 2,   P_R = R_S (de/dt)^2;
 *   one-way:                F = ramp(f_C + R_S de/dt),  V = G(f_C) / K_S,         P_R = (F - ramp(f_C)) de/dt,
 * with ramp(f) = max(0, f) whose corner is rounded over |f| < eps (quadratic, C1: the implicit
 * integrator's Newton iteration needs a continuous slope; ramp = 0 exactly for f <= -eps, so a slack
 * string carries exactly no tension) and G its integral (dV/de = ramp(f_C)).  P_R >= 0 because ramp
 * is non-decreasing; with K_S = 0 the C element is the constant force ramp(T0): V = ramp(T0) e.
 * RE(x) is the real part (the complex-step instance branches on it).
 *
 * Needs: SCALAR, FN(name) and RE(x) (finger_core.c).
 */
static inline SCALAR FN(ramp)(SCALAR f, double eps)
{
    if (RE(f) >= eps) return f;
    if (RE(f) <= -eps) return 0.0;
    return (f + eps) * (f + eps) / (4.0 * eps);
}

static inline SCALAR FN(ramp_integral)(SCALAR f, double eps)
{
    if (RE(f) >= eps) return 0.5 * f * f + eps * eps / 6.0;
    if (RE(f) <= -eps) return 0.0;
    return (f + eps) * (f + eps) * (f + eps) / (12.0 * eps);
}

static void FN(string_element)(double K, double R, double T0, int one_way, double eps, SCALAR e, SCALAR e_dot,
                               SCALAR *F, SCALAR *V, SCALAR *P_diss)
{
    SCALAR f_C = K * e + T0;
    if (!one_way) {
        *F = f_C + R * e_dot;
        *V = 0.5 * K * e * e + T0 * e;
        *P_diss = R * e_dot * e_dot;
        return;
    }
    *F = FN(ramp)(f_C + R * e_dot, eps);
    *V = K > 0.0 ? FN(ramp_integral)(f_C, eps) / K : FN(ramp)(T0, eps) * e;
    *P_diss = (*F - FN(ramp)(f_C, eps)) * e_dot;
}
