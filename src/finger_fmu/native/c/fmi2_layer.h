/* The FMI 2.0 co-simulation layer shared by the native FMUs of finger-fmu, and what each model gives it.
 *
 * fmi2_layer.c implements every fmi2* function once: the state machine (instantiated, initialization
 * mode, step complete, step failed, terminated, error), argument checks (NULL arrays, value references
 * against the model's table, types, causality, non-finite numbers), logging through the host's logger
 * and the FMU state as plain bytes.  A model file (finger_model.c, torque_profile_model.c) defines
 * FL_MODEL: its variable table (generated from the Python tables) and the functions below, which are
 * only called with arguments the layer has checked.  Memory: malloc/free (the modelDescription says
 * canNotUseMemoryManagementFunctions="true"); an FMU state is one malloc'ed block.
 */
#ifndef FMI2_LAYER_H
#define FMI2_LAYER_H

#include "fmi2Functions.h"

enum { FL_REAL, FL_INTEGER, FL_BOOLEAN, FL_STRING };                /* fl_variable.type */
enum { FL_PARAMETER, FL_CALCULATED, FL_INPUT, FL_OUTPUT };           /* fl_variable.causality */
enum { FL_FLAG_INITIALIZED = 1, FL_FLAG_REFUSED = 2 };               /* what the layer's state says */

typedef struct {
    const char *name;
    unsigned char type, causality;
} fl_variable;

typedef struct fl_instance fl_instance;

/* Log through the host's logger: status fmi2OK (category logAll) only when debug logging is on,
 * warnings and errors always.  The text is passed as the argument of "%s", never as a format. */
#if defined(__MINGW32__)
__attribute__((format(gnu_printf, 3, 4))) /* mingw's C99 printf (text.h) */
#elif defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
void fl_log(const fl_instance *fi, fmi2Status status, const char *fmt, ...);

const char *fl_instance_name(const fl_instance *fi);

/* For the models in C with statuses numbered as fmi2Status (models/torque_profile/c/tq_model.h, models/object/c/ob_model.h): a model's
 * status as fmi2Status (0 .. 3; anything else fmi2Error), and a model logger (text.h's tx_sink) whose env
 * is the instance. */
fmi2Status fl_status(int model_status);
void fl_model_log(void *fi, int model_status, const char *text);

typedef struct {
    const char *name; /* modelIdentifier */
    const char *guid;
    unsigned n_vars;
    const fl_variable *vars; /* by value reference 0 .. n_vars-1 */
    int input_derivative_order, output_derivative_order; /* highest order offered (0 or 1) */

    void *(*create)(fl_instance *fi); /* a model with its start values, or NULL (logged) */
    void (*destroy)(void *m);
    /* fmi2SetupExperiment, checked: start_time finite; fmi2OK or fmi2Error (logged, nothing changed) */
    fmi2Status (*setup)(fl_instance *fi, void *m, int tolerance_defined, double tolerance, double start_time);
    /* fmi2ExitInitializationMode: fmi2OK/fmi2Warning, or fmi2Error when the parameters are refused
     * (each problem logged); the instance then goes to the error state */
    fmi2Status (*exit_init)(fl_instance *fi, void *m);
    /* fmi2DoStep from the model's last communication point t over h: fmi2OK, or fmi2Discard
     * (logged) with the model's state as it was */
    fmi2Status (*do_step)(fl_instance *fi, void *m, double t, double h);
    double (*time)(const void *m); /* the last communication point reached, s */

    /* values by value reference (type and causality checked); flags: FL_FLAG_* of the instance.
     * A set returns fmi2OK, fmi2Warning (ignored, logged) or fmi2Error (logged, nothing changed).
     * NULL for the functions of a type the model has no variables of. */
    void (*prepare_get)(void *m, int flags); /* bring what the getters read up to date (or NULL) */
    double (*get_real)(const void *m, unsigned vr);
    fmi2Status (*set_real)(fl_instance *fi, void *m, unsigned vr, double v, int flags);
    int (*get_integer)(const void *m, unsigned vr);
    fmi2Status (*set_integer)(fl_instance *fi, void *m, unsigned vr, int v, int flags);
    int (*get_boolean)(const void *m, unsigned vr);
    fmi2Status (*set_boolean)(fl_instance *fi, void *m, unsigned vr, int v, int flags);
    const char *(*get_string)(const void *m, unsigned vr);
    fmi2Status (*set_string)(fl_instance *fi, void *m, unsigned vr, const char *v, int flags);
    /* first derivative of a Real input over the next doStep (finite); of a Real output at the current
     * communication point (NULL when the order above is 0) */
    void (*set_input_derivative)(void *m, unsigned vr, double v);
    double (*get_output_derivative)(const void *m, unsigned vr);

    /* FMU state as bytes: the size, the bytes (returns the count, -1 if cap is too small), and the
     * restore: checks everything and with commit != 0 replaces the model's state; returns the
     * FL_FLAG_* the state carries, or -1 (logged, nothing changed) */
    long (*state_size)(const void *m);
    long (*state_write)(const void *m, int flags, unsigned char *buf, long cap);
    int (*state_read)(fl_instance *fi, void *m, const unsigned char *buf, long len, int commit);
} fl_model;

extern const fl_model FL_MODEL;

#endif
