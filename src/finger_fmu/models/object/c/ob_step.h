/* The exact step of one axis of the Object (ob_model.h): over a communication step an axis is the linear system
 *     e' = v,   v' = -kappa e - delta v + c0 + c1 tau,   tau in 0..h,
 * with e = r - r_anchor (m), v (m/s), the mass-normalised stiffness kappa = k/m (1/s^2) and damping
 * delta = d/m (1/s), and the acceleration c0 + c1 tau of the force and gravity (m/s^2, m/s^3).  It is
 * advanced by its matrix exponential (ob_step.c), with the integrals of e and v^2 that the energies need. */
#ifndef OB_STEP_H
#define OB_STEP_H

#include "export.h" /* FF_API */

#define OB_AX 6 /* the augmented axis: e, v, integral of e, c0, c1 tau, c1 */

/* The exponentials of one axis for (kappa, delta, h), made once and applied while these stay the same. */
typedef struct {
    int valid;
    double kappa, delta, h;                  /* what E, G were made for */
    double ws;                               /* 1/s: the balancing scale */
    double E[OB_AX][OB_AX], G[OB_AX][OB_AX]; /* balanced, G over the step in units of h */
} ob_axis;

/* Make *ax for kappa >= 0, delta >= 0, h > 0 (finite). */
void ob_axis_make(ob_axis *ax, double kappa, double delta, double h);

/* The step of one axis with ax made for (kappa, delta, h), from e, v: out e, v, the integral of e (m s)
 * and of v^2 (m^2/s) over the step. */
void ob_axis_apply(const ob_axis *ax, double e, double v, double c0, double c1, double out[4]);

/* ob_axis_make and ob_axis_apply in one, for the tests: 0, or -1 when an argument or the result is not
 * finite (or kappa, delta < 0, h <= 0). */
FF_API int ob_axis_step(double kappa, double delta, double h, double e, double v, double c0, double c1, double out[4]);

#endif
