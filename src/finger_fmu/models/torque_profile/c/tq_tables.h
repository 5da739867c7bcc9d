/* Generated from finger_fmu.models.torque_profile.tables: do not edit; after a change of the tables run
 * python -m finger_fmu.models.codegen and commit (tests/models/test_tables.py checks it). */
/* clang-format off */
#ifndef TQ_TABLES_H
#define TQ_TABLES_H

/* value references: the variables of each causality c (PAR, IN, OUT) are consecutive, from
 * TQ_VR_<c> on; TQ_<c>_<NAME> is the index of a variable's first element among them */
#define TQ_N_VARS 30
#define TQ_VR_PAR 0
#define TQ_N_PAR 27
#define TQ_PAR_KIND 0
#define TQ_PAR_AMPLITUDE 3
#define TQ_PAR_FREQUENCY 6
#define TQ_PAR_PHASE 9
#define TQ_PAR_OFFSET 12
#define TQ_PAR_HEIGHT 15
#define TQ_PAR_T_START 18
#define TQ_PAR_DURATION 21
#define TQ_PAR_TABLE 24
#define TQ_VR_OUT 27
#define TQ_N_OUT 3
#define TQ_OUT_TAU 0

#define TQ_NC 3 /* channels */

/* the kinds of a channel's profile (kind 1 .. TP_N_KINDS) and its numbers (torque_profile.h) */
enum { TP_SINE = 1, TP_STEP, TP_RAMP, TP_TABLE, TP_N_KINDS = TP_TABLE };
#define TP_KINDS_TEXT "1 (sine), 2 (step), 3 (ramp), 4 (table)"
static const char *const TP_KIND_NAMES[TP_N_KINDS] = {"sine", "step", "ramp", "table"};
enum { TP_AMPLITUDE, TP_FREQUENCY, TP_PHASE, TP_OFFSET, TP_HEIGHT, TP_T_START, TP_DURATION, TP_N_NUMBERS };
static const char *const TP_NUMBER_NAMES[TP_N_NUMBERS] = {
    "amplitude", "frequency", "phase", "offset", "height", "t_start", "duration"
};

/* the start values, per channel */
static const int TQ_START_KINDS[TQ_NC] = {1, 1, 1};
static const double TQ_START_NUMBERS[TP_N_NUMBERS][TQ_NC] = {
    {0.001, 0.00025, 5e-05}, /* amplitude */
    {0.5, 0.5, 0.5}, /* frequency */
    {0.0, 0.0, 0.0}, /* phase */
    {0.0, 0.0, 0.0}, /* offset */
    {0.0, 0.0, 0.0}, /* height */
    {0.0, 0.0, 0.0}, /* t_start */
    {1.0, 1.0, 1.0}, /* duration */
};
static const char *const TQ_START_TABLES[TQ_NC] = {"0,0; 1,0", "0,0; 1,0", "0,0; 1,0"};

#endif
/* clang-format on */
