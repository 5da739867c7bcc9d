/* Exit guard for the pythonfmu 0.7.0 binary that carries each pythonfmu FMU (Finger, TorqueProfile):
 * a library of its own, so that neither model's compiled code carries it and each pythonfmu FMU
 * vendors only this (finger_fmu._exit_guard, loaded by exit_guard.py with ctypes).
 *
 * That binary keeps its interpreter state in a static std::shared_ptr<PyState>.  At process exit
 * the C++ runtime destroys the static first (an exit handler) and then the library's destructor
 * hook assigns nullptr to the destroyed shared_ptr, releasing freed memory again: a use-after-free
 * that corrupts the heap (abort, status 134, in a later free()).  The guard zeroes the static
 * shared_ptr in an exit handler registered after the library was loaded, so it runs before the
 * static's destructor: both then see an empty pointer and do nothing.  The PyState is left to the
 * operating system with the rest of the process; the interpreter is not finalised at exit.
 */
#include <stdlib.h>
#include <string.h>

#include "export.h" /* FF_API */

FF_API int fp_guard_at_exit(void *shared_ptr); /* called through ctypes only (exit_guard.py) */

#define FP_MAX_GUARDS 32
static void *fp_guarded[FP_MAX_GUARDS];
static int fp_n_guarded;

static void fp_exit_guard(void)
{
    for (int i = 0; i < fp_n_guarded; i++) memset(fp_guarded[i], 0, 2 * sizeof(void *));
}

/* Guard the 16-byte shared_ptr at `shared_ptr` (once per address); 0 on success. */
FF_API int fp_guard_at_exit(void *shared_ptr)
{
    for (int i = 0; i < fp_n_guarded; i++)
        if (fp_guarded[i] == shared_ptr) return 0;
    if (fp_n_guarded == FP_MAX_GUARDS) return -1;
    fp_guarded[fp_n_guarded++] = shared_ptr;
    /* one registration per library, after it was loaded: exit handlers run in reverse order */
    return atexit(fp_exit_guard);
}
