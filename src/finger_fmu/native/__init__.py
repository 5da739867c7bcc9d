"""The native FMI 2.0 binding of the finger-fmu models: C over each model's C, no Python in the host.

``build_native(dest, pythonfmu_fmus)`` writes dest/<name>.fmu for every registered model (build.py's
build_all calls it, and adds the SSPs); the FMI layer's C is in c/; each model's table header is committed in
its room (made by codegen from its tables), the build adds only the GUID.
"""

__all__ = ["build_native"]


def __getattr__(name):  # build_native on first use: `python -m finger_fmu.native.codegen` imports no build code
    if name == "build_native":
        from .build import build_native

        return build_native
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
