"""The native FMI 2.0 binding of the finger-fmu models: C over the compiled core, no Python in the host.

``build_native(dest)`` writes dest/Finger.fmu, dest/TorqueProfile.fmu, dest/Object.fmu and dest/FingerPaper.ssp; the C
sources are in c/, the headers they need from the Python tables are made by codegen at build time.
"""
from .build import build_native

__all__ = ["build_native"]
