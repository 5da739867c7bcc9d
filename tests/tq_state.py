"""The serialized TorqueProfile state, read and written by the tests on their own (models/torque_profile/c/tq_model.c writes
it for both builds), so that a test can craft any field with the CRC made right:

  "TQPROFST" (8) | u32 version | u32 length of the whole state | u32 flags (1 initialised, 2 refused)
  i32 kind[3] | f64 numbers[7][3] (amplitude .. duration, channels 1..3) | f64 time (s) | f64 tau[3] (N m)
  u32 table length[3] (bytes) | the table texts (UTF-8) | u32 CRC-32 (zlib.crc32) of all bytes before it
"""

from __future__ import annotations

import struct
import zlib

MAGIC = b"TQPROFST"
VERSION = 1
INITIALIZED, REFUSED = 1, 2
NUMBERS = ("amplitude", "frequency", "phase", "offset", "height", "t_start", "duration")
_FIXED = struct.Struct("<8sIII3i21dd3d3I")


def unpack(blob: bytes) -> dict:
    """The fields of a state (not checked: the tests' own view of the bytes)."""
    f = _FIXED.unpack_from(blob)
    magic, version, length, flags = f[:4]
    kind, numbers, time, tau, lengths = list(f[4:7]), f[7:28], f[28], list(f[29:32]), f[32:35]
    texts, at = [], _FIXED.size
    for n in lengths:
        texts.append(blob[at : at + n])
        at += n
    return {
        "magic": magic,
        "version": version,
        "length": length,
        "flags": flags,
        "kind": kind,
        "numbers": {name: list(numbers[3 * j : 3 * j + 3]) for j, name in enumerate(NUMBERS)},
        "time": time,
        "tau": tau,
        "tables": texts,
        "crc": struct.unpack_from("<I", blob, at)[0],
    }


def pack(fields: dict, *, length=None, lengths=None, crc=None) -> bytes:
    """The bytes of fields (as unpack gives them; tables as bytes or str); length, lengths and crc override the
    ones that would be right."""
    tables = [t.encode() if isinstance(t, str) else bytes(t) for t in fields["tables"]]
    lengths = list(lengths) if lengths is not None else [len(t) for t in tables]
    size = _FIXED.size + sum(len(t) for t in tables) + 4
    numbers = [v for name in NUMBERS for v in fields["numbers"][name]]
    body = _FIXED.pack(
        fields.get("magic", MAGIC),
        fields.get("version", VERSION),
        size if length is None else length,
        fields["flags"],
        *fields["kind"],
        *numbers,
        fields["time"],
        *fields["tau"],
        *lengths,
    ) + b"".join(tables)
    return body + struct.pack("<I", zlib.crc32(body) if crc is None else crc)


def edit(blob: bytes, **changes) -> bytes:
    """blob with some fields changed (numbers: {name: [3 values]} merged), its length and CRC made right."""
    fields = unpack(blob)
    numbers = changes.pop("numbers", {})
    fields.update(changes)
    fields["numbers"] = {**fields["numbers"], **numbers}
    return pack(fields)
