/* Finger: the finger pair of finger_core.c with its parameters, their checks and warnings, initialization,
 * stepping, inputs, outputs and serialized state.  The one model of Finger.fmu, for both bindings: compiled
 * into finger_fmu.core._core (the pythonfmu FMU calls it through ctypes, and so does finger.FingerPair)
 * and into the native FMU (native/c/finger_model.c puts it behind the FMI layer).
 *
 * Variables by value reference, as finger_table.h (generated from the Python tables) numbers them:
 *   parameters 0 .. FT_N_PAR-1: fixed; any value is taken before initialization and checked by
 *     fg_exit_init (the words of params.FingerParams.problems(), which calls the same checks); Booleans are
 *     0 or 1;
 *   I_A[i,k], I_P[i,k] (calculated, kg m^2): the cuboid inertias of Table 1 from the current parameters;
 *   tau_A[1..3] (N m about the active joints), F_tip[1..3] (N, inertial frame), r_O[1..3] (m), v_O[1..3] (m/s),
 *     the object's centre and velocity: inputs; a non-finite one is kept and refuses the next fg_do_step;
 *     with first derivatives (fmi2SetRealInputDerivatives) the inputs are u + du (tau - t) over the next
 *     step, and u + du h after it;
 *   outputs: fp_outputs, recomputed when read after an input or (before initialization) a parameter changed.
 *
 * No FMI here: statuses are ints numbered as FMI's, flags are the binding's view of its state machine,
 * messages go to the binding's logger as finished text (never a format).  SI units.
 */
#ifndef FINGER_MODEL_H
#define FINGER_MODEL_H

#include <stddef.h>

#include "export.h" /* FF_API */

enum { FG_OK = 0, FG_WARNING = 1, FG_DISCARD = 2, FG_ERROR = 3 }; /* statuses, as fmi2Status */
enum { FG_INITIALIZED = 1, FG_REFUSED = 2 }; /* state flags: initialised; its parameters were refused */

/* Where the model's messages go: status FG_OK (debug), FG_WARNING or FG_ERROR, text UTF-8. */
typedef void (*fg_logger)(void *env, int status, const char *text);

typedef struct fg_model fg_model;

/* A model with the start values at time 0, at rest in its initial configuration; NULL if out of memory.
 * instance_name is copied. */
FF_API fg_model *fg_new(const char *instance_name, fg_logger log, void *env);
FF_API void fg_free(fg_model *m);

/* fmi2SetupExperiment.  A start time that is not finite or beyond the core's +-1e6 s: FG_ERROR (logged), the
 * model unchanged; told says whether the binding returns that to the host (native: 1), else (pythonfmu 0.7,
 * which cannot) fg_exit_init refuses too.  A host tolerance (tolerance_defined) can only tighten rtol, at
 * fg_exit_init; one that is not a number > 0 is ignored with a warning.  FG_OK otherwise. */
FF_API int fg_setup(fg_model *m, double start_time, int tolerance_defined, double tolerance, int told);
/* fmi2ExitInitializationMode: FG_OK or FG_WARNING (the pulley-ratio warnings, logged) with the model at rest
 * in the initial configuration of its parameters at the start time; or FG_ERROR with every problem logged
 * ("invalid parameter: ...", then "Finger refuses to initialise: ..."). */
FF_API int fg_exit_init(fg_model *m);
/* fmi2DoStep from the communication point t over h: FG_OK; or FG_DISCARD (logged) with the state, the
 * integrator and the outputs as they were: t or h not finite, h <= 0, h longer than one call can take, a
 * non-finite input, or an integrator failure.  Call only once initialised. */
FF_API int fg_do_step(fg_model *m, double t, double h);
FF_API double fg_time(const fg_model *m); /* s: the start time, then the last communication point reached */

/* Values by value reference, flags: FG_INITIALIZED, FG_REFUSED of the binding.  fg_prepare brings what the
 * getters read up to date (the model of changed parameters before initialization, the outputs); fg_get_real
 * (any vr but a Boolean's; NaN past the last) and fg_get_boolean (a parameter's) read; fg_get_reals is both,
 * for n value references in one call. */
FF_API void fg_prepare(fg_model *m, int flags);
FF_API double fg_get_real(const fg_model *m, unsigned vr);
FF_API int fg_get_boolean(const fg_model *m, unsigned vr);
FF_API void fg_get_reals(fg_model *m, int flags, const unsigned *vr, size_t n, double *value);

/* Sets of a parameter or an input (others: FG_ERROR, nothing changed); fixed != 0 once initialised.  FG_OK, or
 * FG_WARNING for a parameter when fixed (ignored, logged).  A Boolean is set as 0 or 1 (fg_set_real takes the
 * double as it comes).  An input's first derivative over the next step (finite, checked by the binding). */
FF_API int fg_set_real(fg_model *m, unsigned vr, double v, int fixed);
FF_API int fg_set_boolean(fg_model *m, unsigned vr, int v, int fixed);
FF_API int fg_set_input_derivative(fg_model *m, unsigned vr, double v);

/* The serialized state, models/finger/c/fp_state.c, one byte format for both bindings: its size, the bytes (the count, -1
 * if cap is too small) with the binding's flags, and the restore, which checks everything first (the core's
 * checks, Booleans 0 or 1, the parameters as fg_exit_init checks them when the state says it was initialised,
 * flags that do not contradict, no integrator history before initialization) and with commit != 0 replaces
 * the model's state; returns the state's flags, or -1 (logged, the model unchanged). */
FF_API long fg_state_size(const fg_model *m);
FF_API long fg_state_write(const fg_model *m, int flags, unsigned char *buf, long cap);
FF_API int fg_state_read(fg_model *m, const unsigned char *buf, long len, int commit);

/* For the Python binding (finger_fmu.core, finger.FingerPair, params.FingerParams):
 * the table's counts: variables, parameter values; the name of variable vr ("" past the last); */
FF_API void fg_spec(long out[2]);
FF_API const char *fg_name(unsigned vr);
/* the problems and the warnings of the parameter values par[0 .. FT_N_PAR-1] (value-reference order, Booleans
 * 0 or 1), each sent to log(env, FG_ERROR or FG_WARNING, text) in the words fg_exit_init logs (without its
 * "invalid parameter: "); their number; */
FF_API int fg_parameter_problems(const double *par, fg_logger log, void *env);
FF_API int fg_parameter_warnings(const double *par, fg_logger log, void *env);
/* the model's own arrays, which a binding may work on in place: x[NX], quad[NQUAD], u[NU], out[N_OUT] (the
 * core's, finger_types.h), its integrator work (fp_work) and its parameters (fp_params); */
FF_API void fg_arrays(fg_model *m, double **x, double **quad, double **u, double **out, void **work, void **params);
/* the integrator alone over h with the inputs u (+ du (tau - t), du NULL: held): the core's status (0, or
 * an FP_ERR_* < 0 with nothing changed), no check and no message; the time advances, u stays. */
FF_API int fg_advance(fg_model *m, double h, const double *du);

#endif
