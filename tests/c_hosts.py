"""The C hosts of tests/c_host/ compiled for linux64: cc, fmpy's FMI 2.0 headers, warnings as errors."""

from __future__ import annotations

import subprocess
from pathlib import Path

import fmpy

HOSTS = Path(__file__).parent / "c_host"
FMI_HEADERS = Path(fmpy.__file__).parent / "c-code"
STRICT = ("-std=c99", "-Wall", "-Wextra", "-Werror", "-D_DEFAULT_SOURCE", f"-I{FMI_HEADERS}")


def compile_host(source: str, exe: Path, *flags: str, cc: str = "cc") -> Path:
    """tests/c_host/<source> compiled into exe with flags (optimisation, -g, ...); returns exe."""
    subprocess.run([cc, *flags, *STRICT, "-o", str(exe), str(HOSTS / source), "-ldl", "-lm"], check=True)
    return exe
