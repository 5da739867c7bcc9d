/* Data layout of the finger pair: parameters, state vector, integrator work.
 *
 * Links (rigid bodies) b = 0..5 are 1A 2A 3A 1P 2P 3P; joint j = 0..5 drives
 * link j and connects it to its parent (the finger's base for j = 0, 3, or
 * link j-1).  Joint pair i = 0..2 couples active joint i with passive joint
 * 3+i through two string-tubes.
 *
 * State x (all SI units):
 *   q-part (position-like, NQ = 78): per link r (3, inertial frame, m) and the
 *     rotation matrix R (9, row major, body -> inertial), then the joint angles
 *     theta (6, rad), the displacements of the 1-junctions of the string-tubes;
 *   v-part (velocity-like, NV = 36): per link v (3, inertial frame, m/s) and
 *     w (3, body frame angular velocity, rad/s).
 * Quadratures (integrated alongside, do not feed back): W_in, E_diss, E_fric (J).
 */
#ifndef FINGER_TYPES_H
#define FINGER_TYPES_H

#define NB    6
#define NJ    6
#define NPAIR 3
#define NQ    (NB * 12 + NJ)
#define NV    (NB * 6)
#define NX    (NQ + NV)
#define NQUAD 3
#define NU    12 /* tau_A[3] (N m), F_tip[3] (N, inertial frame), r_O[3] (m), v_O[3] (m/s): the object's centre */
#define U_R_O 6
#define U_V_O 9

enum { FP_NO_OBJECT = 0, FP_CYLINDER = 1, FP_SPHERE = 2, FP_PLATE = 3 }; /* fp_params.object */
#define FP_T_MAX 1e6 /* s: the largest |time| (the integrator's smallest step is 1e-12 |t|) */

#define X_R(b)     ((b) * 12)         /* r of link b */
#define X_ROT(b)   ((b) * 12 + 3)     /* R of link b */
#define X_THETA(j) (NB * 12 + (j))    /* theta of joint j */
#define X_V(b)     (NQ + (b) * 6)     /* v of link b */
#define X_W(b)     (NQ + (b) * 6 + 3) /* w of link b */

/* clang-format off */
/* The fields of fp_params, listed once (the struct below and the table a binding reads its layout from,
 * fp_param_field): S(name) a double, V(name, n) double[n], M(name, rows, cols) double[rows][cols], I(name) int. */
#define FP_PARAMS(S, V, M, I)                                                                                          \
    V(mass, NB)          /* kg */                                                                                      \
    M(inertia, NB, 3)    /* principal moments about the centre of mass, body axes, kg m^2 */                           \
    V(length, NB)        /* l_x, distance proximal -> distal joint, m */                                               \
    V(K_t, NJ)           /* translational coupling stiffness per inertial axis, N/m */                                 \
    V(R_t, NJ)           /* translational coupling damping per inertial axis, N s/m */                                 \
    M(k_r, NJ, 2)        /* rotational coupling stiffness about joint x, y, N m/rad */                                 \
    M(R_r, NJ, 2)        /* rotational coupling damping about joint x, y, N m s/rad */                                 \
    M(K_S, NPAIR, 2)     /* string stiffness, N/m */                                                                   \
    M(R_S, NPAIR, 2)     /* string damping, N s/m */                                                                   \
    M(r_A, NPAIR, 2)     /* pulley radius of string s on the active joint, m */                                        \
    M(r_P, NPAIR, 2)     /* pulley radius of string s on the passive joint, m */                                       \
    V(c, NPAIR)          /* configuration: +1 like, -1 unlike */                                                       \
    M(T0_S, NPAIR, 2)    /* string pretension, N */                                                                    \
    M(one_way, NPAIR, 2) /* 1: the string only pulls (goes slack), 0: it also pushes (the paper's) */                  \
    M(mu_S, NPAIR, 2)    /* friction coefficient of the string in its tube (capstan law) */                            \
    M(wrap_S, NPAIR, 2)  /* wrap angle of the string in its tube at theta_A0, rad */                                   \
    M(dwrap_S, NPAIR, 2) /* growth of the wrap angle with |theta_A - theta_A0|, rad/rad */                             \
    S(eps_F)             /* width of the rounded corner of a one-way string's tension, N */                            \
    S(v_eps)             /* slip velocity over which tube friction builds up, m/s */                                   \
    I(object)            /* the object the passive links touch: FP_NO_OBJECT, FP_CYLINDER, ... (contact.h) */          \
    S(R_O)               /* radius of the cylinder or sphere, m */                                                     \
    S(phi_O)             /* plate normal (cos phi_O, sin phi_O, 0), rad */                                             \
    S(k_c)               /* contact stiffness (the fingertip pad), N/m */                                              \
    S(R_c)               /* contact damping, N s/m */                                                                  \
    S(mu_c)              /* contact friction coefficient */                                                            \
    S(v_eps_c)           /* contact friction regularisation speed, m/s */                                              \
    V(rho, NB)           /* capsule radius of link b, m */                                                             \
    V(stop, NJ)          /* 1: end stops of joint j on */                                                              \
    V(theta_min, NJ)     /* lower end of the range of joint j between its stops, rad */                                \
    V(theta_max, NJ)     /* upper end, rad */                                                                          \
    V(k_stop, NJ)        /* stop stiffness, N m/rad */                                                                 \
    V(R_stop, NJ)        /* stop damping, N m s/rad */                                                                 \
    V(theta0, NJ)        /* joint angles at which the strings are at rest length, rad */                               \
    M(base, 2, 3)        /* joint point of joint 1 of the active, passive finger, m */                                 \
    V(gravity, 3)        /* m/s^2, inertial frame */                                                                   \
    S(rtol)              /* integrator tolerances (their meaning: sdirk4.c) */                                         \
    S(atol)                                                                                                            \
    S(h_max)             /* largest internal step, s */

#define FP_DECLARE_S(name) double name;
#define FP_DECLARE_V(name, n) double name[n];
#define FP_DECLARE_M(name, rows, cols) double name[rows][cols];
#define FP_DECLARE_I(name) int name;
typedef struct {
    FP_PARAMS(FP_DECLARE_S, FP_DECLARE_V, FP_DECLARE_M, FP_DECLARE_I)
} fp_params;
#undef FP_DECLARE_S
#undef FP_DECLARE_V
#undef FP_DECLARE_M
#undef FP_DECLARE_I
/* clang-format on */

/* Everything the integrator carries from one communication step to the next. */
typedef struct {
    double h;           /* step size proposed for the next step, s */
    double h_lu;        /* step size of the factorised Newton matrix, 0 = none */
    double eta;         /* Newton convergence rate estimate */
    double h_k;         /* step size of the last accepted step, whose stage derivatives k_prev are */
    double Jvv[NV][NV]; /* Jacobian block d vdot / d v */
    double P[NV][NV];   /* Jvq Jqv, reused at every refactorisation */
    /* the non-zeros of the blocks Jvq = d vdot / d q and Jqv = d qdot / d v
     * by rows (compressed sparse rows) */
    int vq_start[NV + 1], vq_col[NV * NQ], qv_start[NQ + 1], qv_col[NQ * NV];
    double vq_val[NV * NQ], qv_val[NQ * NV];
    double S[NV][NV];     /* LU factors of the Schur complement */
    double Si[NV][NV];    /* its inverse by columns: Si[c] = S^-1 e_c */
    double k_prev[5][NX]; /* stage derivatives of the last step (predictor) */
    double x_jac[NX];     /* state and inputs at which the Jacobian was taken: with h_lu they */
    double u_jac[NU];     /* determine Jvv, P, the sparse blocks, S and Si, which are rebuilt on restore */
    double J[NX * NX];    /* scratch: the full Jacobian while the blocks above are taken from it */
    int piv[NV];
    int have_jac;  /* Jacobian valid at some recent state */
    int jac_stale; /* recompute the Jacobian before the next step */
    int have_k;    /* k_prev is valid */
    long n_steps, n_reject, n_newton_fail, n_jac, n_lu, n_rhs, n_newton;
} fp_work;

/* Efforts and flows of the couplings, computed with the derivative. */
#define DECLARE_AUX(T, NAME)                                                                                           \
    typedef struct {                                                                                                   \
        T F_J[NJ][3];     /* translational coupling force on the child, inertial, N */                                 \
        T T_J[NJ][3];     /* rotational coupling torque on the child, inertial, N m */                                 \
        T tau_S[NJ];      /* string torque about the joint axis on the child, N m */                                   \
        T theta_dot[NJ];  /* joint rate, rad/s */                                                                      \
        T e_S[NPAIR][2];  /* string extension, m */                                                                    \
        T F_S[NPAIR][2];  /* string tension at the active end, N */                                                    \
        T F_SP[NPAIR][2]; /* string tension at the passive end (after the tube), N */                                  \
        T tau_stop[NJ];   /* end stop torque about the joint axis on the child, N m */                                 \
        T F_cn[3][3];     /* normal contact force on passive link k, inertial, N */                                    \
        T F_ct[3][3];     /* tangential (friction) contact force on passive link k, N */                               \
        T r_c[3][3];      /* contact point of passive link k (closest surface point), m */                             \
        T P_in, P_diss;   /* input power, dissipated power (all R elements), W */                                      \
        T P_fric;         /* power dissipated by tube friction (part of P_diss), W */                                  \
        T E_stored;       /* energy in the C elements and gravity, J */                                                \
    } NAME;

#endif
