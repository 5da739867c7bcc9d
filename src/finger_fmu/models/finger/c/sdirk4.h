/* The integrator's part the serialized state (fp_state.c) needs: what fp_advance carries from one communication
 * step to the next (sd_carried), saved and restored with sd_save/sd_load, and the matrices made again from it
 * (sd_rebuild).  The method itself: sdirk4.c.  Internal to the core (not exported). */
#ifndef SDIRK4_H
#define SDIRK4_H

#include "finger_types.h"

/* What fp_advance needs to undo a refused communication step: everything of
 * the work but its matrices, which sd_rebuild recomputes from x_jac, u_jac, h_lu.
 * Its fields, listed once: scalars X(type, name) and arrays A(name, dimensions). */
/* clang-format off */
#define SD_CARRIED(X, A)                                                                                   \
    X(double, h) X(double, h_lu) X(double, eta) X(double, h_k) A(k_prev, [5][NX]) A(x_jac, [NX]) A(u_jac, [NU]) \
    X(int, have_jac) X(int, jac_stale) X(int, have_k) X(long, n_steps) X(long, n_reject) X(long, n_newton_fail) \
    X(long, n_jac) X(long, n_lu) X(long, n_rhs) X(long, n_newton)
/* clang-format on */

#define SD_FIELD(type, name) type name;
#define SD_ARRAY(name, dims) double name dims;
typedef struct {
    SD_CARRIED(SD_FIELD, SD_ARRAY)
} sd_carried;
#undef SD_FIELD
#undef SD_ARRAY

void sd_save(const fp_work *from, sd_carried *to);
void sd_load(fp_work *to, const sd_carried *from);
/* the Jacobian (jacobian != 0) and the factors (factors != 0) at c's point, then c into w; 0 or the factorisation's error */
int sd_rebuild(const fp_params *p, fp_work *w, const sd_carried *c, int jacobian, int factors);

#endif
