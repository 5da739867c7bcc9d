/* The byte codec of the serialized FMU states, one for every model (the Finger's models/finger/c/fp_state.c,
 * TorqueProfile's models/torque_profile/c/tq_model.c, Object's models/object/c/ob_model.c): little-endian
 * integers and IEEE doubles at any byte offset, whatever the host's byte order, the header that opens each
 * state and the CRC-32 that closes it.  Header-only, static inline (a model uses what it needs); C99,
 * <stdint.h> and <string.h> only.  The native FMUs carry it in sources/. */
#ifndef STATE_CODEC_H
#define STATE_CODEC_H

#include <stdint.h>
#include <string.h>

/* CRC-32 of IEEE 802.3 (as zlib.crc32) of the n bytes at b */
static inline uint32_t sc_crc32(const unsigned char *b, long n)
{
    uint32_t c = 0xFFFFFFFFu;
    for (long i = 0; i < n; i++) {
        c ^= b[i];
        for (int k = 0; k < 8; k++) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

/* writers: put the value at b, return the byte after it */
static inline unsigned char *sc_put_u32(unsigned char *b, uint32_t v)
{
    for (int i = 0; i < 4; i++) b[i] = (unsigned char)(v >> (8 * i));
    return b + 4;
}

static inline unsigned char *sc_put_u64(unsigned char *b, uint64_t v)
{
    for (int i = 0; i < 8; i++) b[i] = (unsigned char)(v >> (8 * i));
    return b + 8;
}

/* n doubles, each as the 64 bits of its IEEE representation */
static inline unsigned char *sc_put_f64(unsigned char *b, const double *v, int n)
{
    for (int k = 0; k < n; k++) {
        uint64_t bits;
        memcpy(&bits, v + k, 8);
        b = sc_put_u64(b, bits);
    }
    return b;
}

/* readers: the value at b */
static inline uint32_t sc_u32(const unsigned char *b)
{
    uint32_t v = 0;
    for (int i = 0; i < 4; i++) v |= (uint32_t)b[i] << (8 * i);
    return v;
}

static inline uint64_t sc_u64(const unsigned char *b)
{
    uint64_t v = 0;
    for (int i = 0; i < 8; i++) v |= (uint64_t)b[i] << (8 * i);
    return v;
}

static inline double sc_f64(const unsigned char *b)
{
    const uint64_t bits = sc_u64(b);
    double v;
    memcpy(&v, &bits, 8);
    return v;
}

/* n doubles from b into v; returns the byte after them */
static inline const unsigned char *sc_get_f64(const unsigned char *b, double *v, int n)
{
    for (int i = 0; i < n; i++, b += 8) v[i] = sc_f64(b);
    return b;
}

/* The start of a state at buf: its magic (8 bytes), format version, the length of the whole state (bytes) and
 * the binding's flags, each u32; returns the byte after them. */
static inline unsigned char *sc_open(unsigned char *buf, const char *magic, uint32_t version, long length, int flags)
{
    memcpy(buf, magic, 8);
    unsigned char *b = sc_put_u32(buf + 8, version);
    b = sc_put_u32(b, (uint32_t)length);
    return sc_put_u32(b, (uint32_t)flags);
}

/* The end of a state written from buf up to b: its CRC-32 appended; returns the state's length in bytes. */
static inline long sc_close(unsigned char *buf, unsigned char *b)
{
    b = sc_put_u32(b, sc_crc32(buf, (long)(b - buf)));
    return (long)(b - buf);
}

/* In a restore: the reason into the char array why, then to the function's label done (needs <stdio.h>). */
#define SC_REFUSED(why, ...)                                                                                           \
    do {                                                                                                               \
        snprintf(why, sizeof why, __VA_ARGS__);                                                                        \
        goto done;                                                                                                     \
    } while (0)

#endif
