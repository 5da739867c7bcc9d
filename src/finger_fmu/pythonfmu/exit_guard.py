"""Guard the host process against the exit crash of the pythonfmu 0.7.0 binary (see exit_guard.c).

At build time `locate()` reads the ELF symbol table of the binary for the offsets of the static
`(anonymous namespace)::pyState` and of an exported anchor; the FMU carries them in
resources/exit_guard.json.  Every FMU instance calls `install(resources)`, which finds the
loaded library, computes the address and hands it to the guard library (_exit_guard, compiled from
exit_guard.c beside this file; it needs nothing but the C runtime) once per library.  Both pythonfmu
FMUs carry it; neither needs the other's compiled model for it.
"""

from __future__ import annotations

import ctypes
import json
import os
import struct
from pathlib import Path

from ..clib import load

GUARD_FILE = "exit_guard.json"
TARGET = "_ZN12_GLOBAL__N_17pyStateE"  # (anonymous namespace)::pyState
ANCHOR = "fmi2Instantiate"
_installed: set = set()


LIB = load(
    Path(__file__).parent,
    "_exit_guard",
    "the compiled exit guard",
    {"fp_guard_at_exit": (ctypes.c_int, [ctypes.c_void_p])},
)  # the address of the binary's static


def elf_symbols(path: Path, names) -> dict:
    """Values of the named symbols in the .symtab of a 64-bit little-endian ELF file."""
    data = Path(path).read_bytes()
    if data[:4] != b"\x7fELF" or data[4] != 2 or data[5] != 1:
        return {}
    (shoff,) = struct.unpack_from("<Q", data, 0x28)
    shentsize, shnum = struct.unpack_from("<HH", data, 0x3A)
    sections = [struct.unpack_from("<IIQQQQIIQQ", data, shoff + i * shentsize) for i in range(shnum)]
    found = {}
    for _name, kind, _flags, _addr, offset, size, link, _info, _align, entsize in sections:
        if kind != 2:  # SHT_SYMTAB
            continue
        strtab = sections[link]
        for k in range(size // entsize):
            st_name, _st_info, _st_other, _st_shndx, st_value, _st_size = struct.unpack_from(
                "<IBBHQQ", data, offset + k * entsize
            )
            start = strtab[4] + st_name
            name = data[start : data.index(b"\0", start)].decode(errors="replace")
            if name in names:
                found[name] = st_value
    return found


def locate(binary: Path, library: str) -> dict | None:
    """What resources/exit_guard.json holds for an FMU whose binary is `binary`, or None."""
    sym = elf_symbols(binary, {TARGET, ANCHOR})
    if set(sym) != {TARGET, ANCHOR}:
        return None
    return {"library": library, "anchor": ANCHOR, "anchor_offset": sym[ANCHOR], "target_offset": sym[TARGET]}


def install(resources) -> bool:
    """Guard the loaded binary of the FMU whose resources folder this is; True when guarded."""
    if resources is None or os.name != "posix":
        return False
    try:
        info = json.loads((Path(resources) / GUARD_FILE).read_text())
        path = (Path(resources).parent / info["library"]).resolve()
        if str(path) in _installed:
            return True
        lib = ctypes.CDLL(str(path), mode=os.RTLD_NOW | getattr(os, "RTLD_NOLOAD", 4))
    except (OSError, ValueError, KeyError):
        return False  # not running from an extracted FMU (e.g. while it is being built)

    base = ctypes.cast(getattr(lib, info["anchor"]), ctypes.c_void_p).value - info["anchor_offset"]
    ok = LIB.fp_guard_at_exit(ctypes.c_void_p(base + info["target_offset"])) == 0
    if ok:
        _installed.add(str(path))
    return ok
