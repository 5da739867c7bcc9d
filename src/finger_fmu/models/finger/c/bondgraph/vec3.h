/* 3-vector and 3x3 (row-major) helpers, instantiated for SCALAR (see finger_core.c).
 *
 * Needs: SCALAR and FN(name) (finger_core.c).
 */
static inline void FN(mv)(const SCALAR *R, const SCALAR *x, SCALAR *y) /* y = R x */
{
    for (int i = 0; i < 3; i++) y[i] = R[3 * i] * x[0] + R[3 * i + 1] * x[1] + R[3 * i + 2] * x[2];
}
static inline void FN(mtv)(const SCALAR *R, const SCALAR *x, SCALAR *y) /* y = R^T x */
{
    for (int i = 0; i < 3; i++) y[i] = R[i] * x[0] + R[3 + i] * x[1] + R[6 + i] * x[2];
}
static inline void FN(mtm)(const SCALAR *A, const SCALAR *B, SCALAR *C) /* C = A^T B */
{
    for (int i = 0; i < 3; i++)
        for (int k = 0; k < 3; k++) C[3 * i + k] = A[i] * B[k] + A[3 + i] * B[3 + k] + A[6 + i] * B[6 + k];
}
static inline void FN(cross)(const SCALAR *a, const SCALAR *b, SCALAR *c)
{
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
}
static inline SCALAR FN(dot)(const SCALAR *a, const SCALAR *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
