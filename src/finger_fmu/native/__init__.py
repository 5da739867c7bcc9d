"""The native FMI 2.0 binding of the finger-fmu models: C over the compiled core, no Python in the host.

``build_native(dest)`` writes dest/Finger.fmu, dest/TorqueProfile.fmu, dest/Object.fmu and dest/FingerPaper.ssp; the C
sources are in c/, the headers they need from the Python tables are made by codegen (the Finger's table
core/finger_table.h is committed, the rest is written at build time).
"""

__all__ = ["build_native"]


def __getattr__(name):  # build_native on first use: `python -m finger_fmu.native.codegen` imports no build code
    if name == "build_native":
        from .build import build_native

        return build_native
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
