/* TorqueProfile: three channels of torque_profile.h with their parameters, the checks and messages of
 * initialization and stepping, and the serialized state.  The one model of TorqueProfile.fmu, for both
 * bindings: compiled into finger_fmu.models.torque_profile._torque_profile (the pythonfmu FMU calls it through ctypes) and
 * into the native FMU (native/c/torque_profile_model.c puts it behind the FMI layer).
 *
 * No FMI here: statuses are ints numbered as FMI's, flags are the binding's view of its state machine,
 * messages go to the binding's logger as finished text (never a format).  Times in s, torques in N m.
 *
 * Parameters: per channel i (0-based here) kind, the numbers TP_AMPLITUDE .. TP_DURATION and the table
 * text.  Every set before initialization remakes the three profiles at the model's time; the outputs tau
 * follow only when all three are valid (else the last valid profiles and outputs are kept).  A set after
 * initialization is ignored with a warning.
 */
#ifndef TQ_MODEL_H
#define TQ_MODEL_H

#include <stddef.h>

#include "torque_profile.h" /* TP_*, FF_API */

#define TQ_NC 3 /* channels */

enum { TQ_OK = 0, TQ_WARNING = 1, TQ_DISCARD = 2, TQ_ERROR = 3 }; /* statuses, as fmi2Status */
enum { TQ_INITIALIZED = 1, TQ_REFUSED = 2 }; /* state flags: initialised; its parameters were refused */

/* Where the model's messages go: status TQ_WARNING or TQ_ERROR, text UTF-8 (host text shown in it). */
typedef void (*tq_logger)(void *env, int status, const char *text);

typedef struct tq_model tq_model;

/* A model with the start values (the paper's eqs 7-9 on all channels) at time 0; NULL if out of memory.
 * instance_name is copied, for the messages. */
FF_API tq_model *tq_new(const char *instance_name, tq_logger log, void *env);
FF_API void tq_free(tq_model *m);

/* Values: channel i in 0..TQ_NC-1, number j in 0..TP_N_NUMBERS-1 (others give 0, NaN or "") */
FF_API int tq_kind(const tq_model *m, int i);
FF_API double tq_number(const tq_model *m, int j, int i);
FF_API const char *tq_table(const tq_model *m, int i);
FF_API double tq_tau(const tq_model *m, int i);   /* N m, the profile at tq_time */
FF_API double tq_slope(const tq_model *m, int i); /* N m/s, d tau/dt at tq_time, right-hand at kinks */
FF_API double tq_time(const tq_model *m);         /* s: the start time, then the last point reached */

/* Parameter sets; fixed != 0 once initialised.  TQ_OK; TQ_WARNING (fixed: ignored, logged); TQ_ERROR for
 * a table of more than TP_MAX_TABLE_CHARS characters, not UTF-8 or holding a NUL (logged, the old one
 * kept).  Any int kind and any double are taken: initialization checks them. */
FF_API int tq_set_kind(tq_model *m, int i, int v, int fixed);
FF_API int tq_set_number(tq_model *m, int j, int i, double v, int fixed);
FF_API int tq_set_table(tq_model *m, int i, const char *text, size_t n, int fixed);

/* The start time: TQ_OK, or TQ_ERROR (logged) when it is not finite; the time is then kept and
 * tq_exit_init refuses. */
FF_API int tq_setup(tq_model *m, double start_time);
/* Initialization: TQ_OK, or TQ_ERROR with every problem logged ("invalid parameter: channel i: why"). */
FF_API int tq_exit_init(tq_model *m);
/* From the communication point t over h (both checked here too): TQ_OK with tau the profiles at t + h, or
 * TQ_DISCARD (logged) with the time and outputs as they were.  Call only once initialised. */
FF_API int tq_do_step(tq_model *m, double t, double h);

/* The serialized state, one byte format for both bindings (see tq_model.c): its size, the bytes (the count,
 * -1 if cap is too small) with the binding's flags, and the restore, which checks everything first and
 * with commit != 0 replaces the model's parameters, time and outputs; returns the state's flags, or -1
 * (logged, the model unchanged). */
#define TQ_STATE_VERSION 1u
FF_API long tq_state_size(const tq_model *m);
FF_API long tq_state_write(const tq_model *m, int flags, unsigned char *buf, long cap);
FF_API int tq_state_read(tq_model *m, const unsigned char *buf, long len, int commit);

#endif
