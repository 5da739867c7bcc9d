"""Loading the project's compiled libraries (extension modules without a Python API) with ctypes."""
from __future__ import annotations

import ctypes
from pathlib import Path


def load(folder: Path, stem: str, what: str) -> ctypes.CDLL:
    """The library `stem`* (.so, .pyd or .dylib, as setuptools named it) in folder; ImportError names `what`."""
    candidates = sorted(p for ext in ("so", "pyd", "dylib") for p in Path(folder).glob(f"{stem}*.{ext}"))
    if not candidates:
        raise ImportError(f"{what} ({stem}.*) is missing in {folder}; reinstall finger-fmu")
    return ctypes.CDLL(str(candidates[0]))
