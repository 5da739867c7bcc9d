/* A unilateral C/R pair (a compliant one-sided constraint: end stops, contact), on the penetration d
 * (> 0 when engaged) and its rate:
 *   f = max(0, k d + R w(d) dd/dt)  for d > 0, else 0;    V = k d^2 / 2,    P_R = (f - k d) dd/dt >= 0,
 * where w(d) = 3 s^2 - 2 s^3, s = min(d / d_w, 1), fades the damping in over the first d_w of
 * penetration so that f is continuous at contact, and the max() lets it release without pulling.
 * f pushes the two sides apart.
 *
 * Needs: SCALAR, FN(name) and RE(x) (finger_core.c).
 */
static void FN(unilateral_cr)(double k, double R, double d_w, SCALAR d, SCALAR d_dot, SCALAR *f, SCALAR *V,
                              SCALAR *P_diss)
{
    if (RE(d) <= 0.0) {
        *f = 0.0, *V = 0.0, *P_diss = 0.0;
        return;
    }
    SCALAR s = d / d_w, w = RE(d) < d_w ? s * s * (3.0 - 2.0 * s) : 1.0;
    SCALAR fs = k * d + R * w * d_dot;
    *f = RE(fs) > 0.0 ? fs : 0.0;
    *V = 0.5 * k * d * d;
    *P_diss = (*f - k * d) * d_dot;
}
