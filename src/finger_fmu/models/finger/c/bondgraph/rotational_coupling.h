/* Rotational coupling of a joint (Table 3): C:k and R:r against relative
 * rotation about the joint's x and y axes; rotation about the joint axis z is
 * free and is the joint angle.
 *
 * U = R_p^T R_c is the child's orientation in the parent frame and
 * u = U e_z the child's joint axis seen from the parent.  The C element stores
 *   V = (k_x u_y^2 + k_y u_x^2) / 2      (= (k_x alpha^2 + k_y beta^2)/2 for
 *                                          small tilts alpha about x, beta about y)
 * whose efforts, with g = dV/du = (k_y u_x, k_x u_y, 0), are the body-frame
 * torques  u x g  on the parent and  -e_z x (U^T g)  on the child: exactly
 * conservative for any orientation.  The R element acts on the relative
 * angular velocity in the parent frame  w_r = U w_c - w_p:
 *   d = -(r_x w_rx, r_y w_ry, 0),  torque U^T d on the child, -d on the parent.
 * The joint rate is the free flow  theta_dot = w_rz.
 *
 * Needs: SCALAR and FN(name) (finger_core.c), vec3.h (mv, mtv, mtm, cross).
 */
static void FN(rotational_coupling)(const double *k, const double *r, const SCALAR *R_p, const SCALAR *w_p,
                                    const SCALAR *R_c, const SCALAR *w_c, SCALAR *U, SCALAR *tau_Bp, SCALAR *tau_Bc,
                                    SCALAR *theta_dot, SCALAR *P_diss, SCALAR *V)
{
    FN(mtm)(R_p, R_c, U);
    SCALAR u[3] = {U[2], U[5], U[8]};
    SCALAR g[3] = {k[1] * u[0], k[0] * u[1], 0.0};
    SCALAR Utg[3], ez[3] = {0.0, 0.0, 1.0};
    FN(mtv)(U, g, Utg);
    FN(cross)(u, g, tau_Bp);
    FN(cross)(ez, Utg, tau_Bc);
    SCALAR Uw[3], wr[3];
    FN(mv)(U, w_c, Uw);
    for (int i = 0; i < 3; i++) wr[i] = Uw[i] - w_p[i];
    SCALAR d[3] = {-r[0] * wr[0], -r[1] * wr[1], 0.0}, Utd[3];
    FN(mtv)(U, d, Utd);
    for (int i = 0; i < 3; i++) {
        tau_Bc[i] = Utd[i] - tau_Bc[i];
        tau_Bp[i] -= d[i];
    }
    *theta_dot = wr[2];
    *P_diss = r[0] * wr[0] * wr[0] + r[1] * wr[1] * wr[1];
    *V = 0.5 * (k[0] * u[1] * u[1] + k[1] * u[0] * u[0]);
}
