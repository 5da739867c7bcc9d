/* The torque profile of one channel, the model of TorqueProfile.fmu (no FMI here): tau(t) in N m, t in s.
 *   TP_SINE   offset + amplitude sin(2 pi frequency t + phase)
 *   TP_STEP   offset, and offset + height from t_start on
 *   TP_RAMP   offset until t_start, then linearly to offset + height over duration, then held
 *   TP_TABLE  piecewise linear through the points "t1,v1; t2,v2; ..." (s, N m), held outside them
 */
#ifndef TORQUE_PROFILE_H
#define TORQUE_PROFILE_H

#include <stddef.h>

#include "export.h" /* FF_API */

/* The kinds of profile, and the numbers of a channel (their units in brackets).  The one source of these
 * names: finger_fmu.models.torque_profile.slave reads them from the library for its FMI variables. */
enum { TP_SINE = 1, TP_STEP, TP_RAMP, TP_TABLE, TP_N_KINDS = TP_TABLE };
enum {
    TP_AMPLITUDE, /* [N.m] sine amplitude */
    TP_FREQUENCY, /* [Hz]  sine frequency */
    TP_PHASE,     /* [rad] sine phase */
    TP_OFFSET,    /* [N.m] constant part (all kinds but table) */
    TP_HEIGHT,    /* [N.m] step or ramp height */
    TP_T_START,   /* [s]   time of the step, or start of the ramp */
    TP_DURATION,  /* [s]   duration of the ramp */
    TP_N_NUMBERS
};
extern const char *const TP_KIND_NAMES[TP_N_KINDS];     /* "sine", "step", "ramp", "table" */
extern const char *const TP_NUMBER_NAMES[TP_N_NUMBERS]; /* "amplitude" .. "duration" */
#define TP_KINDS_TEXT "1 (sine), 2 (step), 3 (ramp), 4 (table)"
#define TP_MAX_TABLE_CHARS 1000000 /* longest table text, characters (about 50 000 points) */
#define TP_SHOWN 80                /* characters of host text echoed in a message */

typedef struct {
    int kind;
    double c[TP_N_NUMBERS]; /* amplitude (N m), frequency (Hz), phase (rad), offset, height (N m),
                             * t_start, duration (s), indexed by TP_AMPLITUDE .. */
    long n;                 /* points of a table */
    double *t, *v;          /* their times (s, strictly increasing) and values (N m) */
} tp_profile;

/* Make *p from the channel's kind, numbers and table text (parsed for TP_TABLE only).  0, or -1 with the
 * reason in why ("duration = 0.0 s must be > 0 for a ramp"); *p is then empty.  Free with tp_clear. */
int tp_make(tp_profile *p, int kind, const double *numbers, const char *table, char *why, size_t why_size);

void tp_clear(tp_profile *p);

/* tau(t) into *v: 0, or -1 with why when it is not a finite number. */
int tp_value(const tp_profile *p, double t, double *v, char *why, size_t why_size);

/* d tau/dt at t, right-hand at the kinks (N m/s): 0 for steps and outside ramps and tables. */
double tp_slope(const tp_profile *p, double t);

#endif
