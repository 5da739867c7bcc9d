/* Object: a rigid object that the finger grasps, translating in 3D (no rotation), free or spring-mounted
 * per inertial axis k = 1..3:
 *     m_O dv_k/dt = F_O,k + m_O g_k - k_mount,k (r_k - r_anchor,k) - d_mount,k v_k,     dr_k/dt = v_k.
 * The one model of Object.fmu, for both bindings: compiled into finger_fmu.models.object._object (the pythonfmu
 * FMU calls it through ctypes) and into the native FMU (native/c/object_model.c puts it behind the FMI
 * layer).  Each axis is a linear system: over a communication step with F_O linear in time (held, or
 * u + du (t - t_k) where the host passes input derivatives) it is advanced by its exact solution, the
 * matrix exponential of the axis (ob_step.h), and so are the energies.  No FMI here: statuses are ints
 * numbered as FMI's, flags the binding's view of its state machine, messages finished text for the
 * binding's logger.  SI units: m, s, kg, N, J; every vector in the inertial frame.
 */
#ifndef OB_MODEL_H
#define OB_MODEL_H

#include <stddef.h>

#include "export.h" /* FF_API */

enum { OB_OK = 0, OB_WARNING = 1, OB_DISCARD = 2, OB_ERROR = 3 }; /* statuses, as fmi2Status */
enum { OB_INITIALIZED = 1, OB_REFUSED = 2 }; /* state flags: initialised; its parameters were refused */

/* The parameters, in the order of the FMU's value references, each a scalar or a 3-vector (x, y, z).
 * The one source of their names, units, descriptions, checks, ranges and start values: finger_fmu.models.object.binding
 * reads this table from the library and makes its params.ParamSpec rows from it. */
enum { OB_M, OB_R0, OB_V0, OB_K_MOUNT, OB_D_MOUNT, OB_R_ANCHOR, OB_G, OB_N_PARAMS };
enum { OB_POSITIVE, OB_NONNEGATIVE, OB_FINITE }; /* checks: > 0, >= 0, finite; and within [low, high] */
typedef struct {
    const char *name;
    int size; /* 1 or 3 */
    const char *unit, *description;
    int check;
    double low, high;
    double start[3];
} ob_param;
extern const ob_param OB_PARAMS[OB_N_PARAMS];
#define OB_N_PAR 19 /* scalar parameter values: 1 + 6 x 3 */

/* The outputs, in the order of their value references after the inputs F_O[1..3] (N). */
enum { OB_OUT_R, OB_OUT_V, OB_OUT_E_KIN, OB_OUT_E_MOUNT, OB_OUT_E_DISS, OB_OUT_W_F, OB_OUT_W_G, OB_N_OUTPUTS };
typedef struct {
    const char *name;
    int size;
    const char *unit, *description;
} ob_output_info;
extern const ob_output_info OB_OUTPUTS[OB_N_OUTPUTS];
#define OB_N_OUT 11 /* scalar outputs: r_O[3], v_O[3], the five energies */
#define OB_SHOWN 80 /* characters of the instance name echoed in a message */

/* Where the model's messages go: status OB_WARNING or OB_ERROR, text UTF-8. */
typedef void (*ob_logger)(void *env, int status, const char *text);

typedef struct ob_model ob_model;

/* A model with the start values at time 0; NULL if out of memory.  instance_name is copied. */
FF_API ob_model *ob_new(const char *instance_name, ob_logger log, void *env);
FF_API void ob_free(ob_model *m);

/* Values.  Parameter value k in 0..OB_N_PAR-1 (m_O, r0_O[1..3], v0_O[1..3], ...), input F_O[i] and its
 * derivative i in 0..2 (N, N/s), output j in 0..OB_N_OUT-1; others give NaN. */
FF_API double ob_par(const ob_model *m, int k);
FF_API double ob_input(const ob_model *m, int i);
FF_API double ob_output(const ob_model *m, int j);
FF_API double ob_time(const ob_model *m); /* s: the start time, then the last communication point reached */

/* Sets.  A parameter: OB_OK, or OB_WARNING when fixed != 0 (initialised: ignored, logged); any double is
 * taken, initialization checks it; before initialization the state (r_O, v_O) follows r0_O, v0_O while all
 * parameters pass the checks.  An input: any double (a non-finite one refuses the next step).  Its
 * derivative (native binding): d F_O,i/dt over the next step only, finite (checked by the FMI layer). */
FF_API int ob_set_par(ob_model *m, int k, double v, int fixed);
FF_API int ob_set_input(ob_model *m, int i, double v);
FF_API int ob_set_input_derivative(ob_model *m, int i, double v);

/* The start time: OB_OK, or OB_ERROR (logged) when it is not finite; ob_exit_init then refuses. */
FF_API int ob_setup(ob_model *m, double start_time);
/* Initialization: OB_OK with the object at r0_O, v0_O, or OB_ERROR with every problem logged
 * ("invalid parameter: m_O = -1.0 kg must be > 0 (...)"). */
FF_API int ob_exit_init(ob_model *m);
/* From the communication point t over h: OB_OK, the object at t + h; or OB_DISCARD (logged) with the
 * state and outputs as they were: t, h or t + h not finite, h <= 0, a non-finite input, or a result
 * beyond the representable state.  Call only once initialised. */
FF_API int ob_do_step(ob_model *m, double t, double h);

/* The serialized state, one byte format for both bindings (see ob_model.c): its size, the bytes (the
 * count, -1 if cap is too small) with the binding's flags, and the restore, which checks everything first
 * and with commit != 0 replaces the model's state; returns the state's flags, or -1 (logged, unchanged). */
#define OB_STATE_VERSION 1u
FF_API long ob_state_size(const ob_model *m);
FF_API long ob_state_write(const ob_model *m, int flags, unsigned char *buf, long cap);
FF_API int ob_state_read(ob_model *m, const unsigned char *buf, long len, int commit);

#endif
