/* Translational coupling of a joint (Table 2): C:K_t and R:R_t on the
 * separation of the joint points of the two bodies it connects.
 *
 * a, b: joint point in the parent, child body frame (m).  With
 *   Delta     = (r_c + R_c b) - (r_p + R_p a)                       (inertial)
 *   Delta_dot = v_c + R_c (w_c x b) - v_p - R_p (w_p x a)
 * the force on the child is F = -K_t Delta - R_t Delta_dot (on the parent -F),
 * acting at the joint points; the body-frame moments are b x (R_c^T F) on the
 * child and -a x (R_p^T F) on the parent.  The parent may be the fixed base
 * (R_p = I, v_p = w_p = 0, a = 0).  Dissipated power R_t |Delta_dot|^2, stored energy
 * K_t |Delta|^2 / 2.
 *
 * Needs: SCALAR and FN(name) (finger_core.c), vec3.h (mv, mtv, cross, dot).
 */
static void FN(translational_coupling)(double K_t, double R_t, const SCALAR *r_p, const SCALAR *R_p, const SCALAR *v_p,
                                       const SCALAR *w_p, const double *a, const SCALAR *r_c, const SCALAR *R_c,
                                       const SCALAR *v_c, const SCALAR *w_c, const double *b, SCALAR *F, SCALAR *tau_Bp,
                                       SCALAR *tau_Bc, SCALAR *P_diss, SCALAR *V)
{
    SCALAR as[3] = {a[0], a[1], a[2]}, bs[3] = {b[0], b[1], b[2]};
    SCALAR pa[3], pb[3], wa[3], wb[3], vpa[3], vpb[3];
    FN(mv)(R_p, as, pa);
    FN(mv)(R_c, bs, pb);
    FN(cross)(w_p, as, wa);
    FN(cross)(w_c, bs, wb);
    FN(mv)(R_p, wa, vpa);
    FN(mv)(R_c, wb, vpb);
    SCALAR dd[3], dl[3];
    for (int i = 0; i < 3; i++) {
        dl[i] = r_c[i] + pb[i] - r_p[i] - pa[i];
        dd[i] = v_c[i] + vpb[i] - v_p[i] - vpa[i];
        F[i] = -K_t * dl[i] - R_t * dd[i];
    }
    *P_diss = R_t * FN(dot)(dd, dd);
    *V = 0.5 * K_t * FN(dot)(dl, dl);
    SCALAR Fc[3], Fp[3];
    FN(mtv)(R_c, F, Fc);
    FN(mtv)(R_p, F, Fp);
    FN(cross)(bs, Fc, tau_Bc);
    FN(cross)(as, Fp, tau_Bp);
    for (int i = 0; i < 3; i++) tau_Bp[i] = -tau_Bp[i];
}
