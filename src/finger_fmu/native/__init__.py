"""The native FMI 2.0 binding of the finger-fmu models: C over each model's C, no Python in the host.

``build_native(dest)`` writes dest/<name>.fmu for every registered model from its tables and C, without pythonfmu
(build.py's build_all calls it, and adds the SSPs); the FMI layer's C is in c/; each model's table header is
committed in its room (made by models/codegen.py from its tables), the build adds <room>_vars.h with the GUID
(codegen.py).
"""

__all__ = ["build_native"]


def __getattr__(name):  # build_native on first use: the codegen imports no build code
    if name == "build_native":
        from .build import build_native

        return build_native
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
