/* Rigid body (paper sec. 1.2.1, Fig. 3, eqs 1-2): the I elements of one link.
 *
 * Translation in the inertial frame 0:  M dv/dt = sum F_i + M g        (eq. 1)
 * Rotation in the body frame B (Euler, with the gyroscopic term of the
 * EJS junction):  I dw/dt = tau_B - w x (I w)                           (eq. 2)
 * Kinematics:  dr/dt = v,  dR/dt = R [w]x.
 * F (inertial frame) and tau_B (body frame) are the sums of the efforts of
 * all couplings bonded to the link.
 *
 * Needs: SCALAR and FN(name) (finger_core.c), vec3.h (cross).
 */
static void FN(rigid_body)(const SCALAR *R, const SCALAR *v, const SCALAR *w, double mass, const double *inertia,
                           const double *gravity, const SCALAR *F, const SCALAR *tau_B, SCALAR *r_dot, SCALAR *R_dot,
                           SCALAR *v_dot, SCALAR *w_dot)
{
    for (int i = 0; i < 3; i++) {
        r_dot[i] = v[i];
        v_dot[i] = F[i] / mass + gravity[i];
        /* (R [w]x)_ik = sum_m R_im [w]x_mk */
        R_dot[3 * i + 0] = R[3 * i + 1] * w[2] - R[3 * i + 2] * w[1];
        R_dot[3 * i + 1] = R[3 * i + 2] * w[0] - R[3 * i + 0] * w[2];
        R_dot[3 * i + 2] = R[3 * i + 0] * w[1] - R[3 * i + 1] * w[0];
    }
    SCALAR Iw[3] = {inertia[0] * w[0], inertia[1] * w[1], inertia[2] * w[2]};
    SCALAR gyro[3];
    FN(cross)(w, Iw, gyro);
    for (int i = 0; i < 3; i++) w_dot[i] = (tau_B[i] - gyro[i]) / inertia[i];
}
