"""The native FMI 2.0 binding of the finger-fmu models: C over each model's C, no Python in the host.

``build_native(dest, pythonfmu_fmus)`` writes dest/<name>.fmu for every registered model (build.py's
build_all calls it, and adds the SSPs); the FMI layer's C is in c/, the headers each model's C needs from its
tables are made by codegen at build time.
"""
from .build import build_native

__all__ = ["build_native"]
