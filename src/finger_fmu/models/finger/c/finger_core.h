/* The finger core's functions (finger_core.c, sdirk4.c, fp_state.c) for the C code that calls them: the
 * Finger model (finger_model.c) in both bindings.  The Python binding's ctypes prototypes (models/finger/binding.py)
 * are the same.  finger_core.c includes this header, so a definition that drifts from its prototype does
 * not compile. */
#ifndef FINGER_CORE_H
#define FINGER_CORE_H

#include "finger_types.h"

#define N_OUT 211 /* outputs fp_outputs writes, in the order of finger_fmu.finger.OUTPUTS */

/* The parameters fp_params_from reads, by their names in params.PARAMETERS.  A binding passes at[FP_AT_name]:
 * the index, in its vector of parameter values (value reference order), of the parameter's first element
 * (arrays row-major); the Finger model makes at from the table of variables (finger_table.h). */
#define FP_PAR_NAMES(X)                                                                                             \
    X(M_A) X(M_P) X(l_x_A) X(l_x_P) X(t_y_A) X(t_y_P) X(t_z_A) X(t_z_P) X(K_t_A) X(K_t_P) X(R_t_A) X(R_t_P)        \
    X(k_r_A) X(k_r_P) X(R_r_A) X(R_r_P) X(theta0_A) X(theta0_P) X(stop_A) X(stop_P) X(anatomical_limits)           \
    X(theta_min_A) X(theta_min_P) X(theta_max_A) X(theta_max_P) X(k_stop_A) X(k_stop_P) X(R_stop_A) X(R_stop_P)    \
    X(r_base_A) X(r_base_P) X(K_S) X(R_S) X(r_pulley_A) X(r_pulley_P) X(T0_S) X(one_way) X(mu_S) X(wrap_S)          \
    X(dwrap_S) X(like) X(eps_F_S) X(v_eps_S) X(object) X(R_O) X(phi_O) X(k_c) X(R_c) X(mu_c) X(v_eps_c) X(g)       \
    X(rtol) X(atol) X(h_max)
#define FP_AT_ENUM(name) FP_AT_##name,
enum { FP_PAR_NAMES(FP_AT_ENUM) FP_N_AT };
#undef FP_AT_ENUM

/* finger_core.c */
int fp_sizes(int *out);
int fp_param_field(int k, const char **name, long *offset, long *size);
const char *fp_at_name(int k);
void fp_params_from(const double *par, const int *at, fp_params *p);
int fp_state_block(int k, const char **name, int *first, int *stride, int *count);
void fp_initial_state(const fp_params *p, double *x);
void fp_rhs(const fp_params *p, const double *x, const double *u, double *xd, double *quad_dot);
void fp_jacobian(const fp_params *p, const double *x, const double *u, double *J);
void fp_outputs(const fp_params *p, const fp_work *w, const double *x, const double *quad, const double *u,
                double *out);

/* sdirk4.c: the integrator.  fp_advance returns 0 or one of the negative FP_ERR_* (sdirk4.c) */
void fp_reset_work(fp_work *w);
int fp_advance(const fp_params *p, fp_work *w, double *x, double *quad, double t, double H, const double *u,
               const double *du, double *out);
int fp_max_steps(void);
double fp_time_limit(void);
void fp_stats(const fp_work *w, long *out);

/* fp_state.c: the serialized state */
long fp_state_size(int n_par);
long fp_state_write(const fp_work *w, double t, const double *x, const double *quad, const double *u,
                    const double *par, int n_par, int flags, double start_time, unsigned char *buf, long cap);
int fp_state_read(const unsigned char *buf, long len, int n_par, double *par, int *flags, double *start_time,
                  double *t, double *x, double *quad, double *u, fp_work *w, char *why, int why_size);
int fp_work_rebuild(const fp_params *p, fp_work *w, char *why, int why_size);

#endif
