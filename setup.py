"""Builds the compiled finger core; all metadata is in pyproject.toml."""
from setuptools import Extension, setup

setup(
    ext_modules=[
        Extension(
            "finger_fmu.core._core",
            sources=["src/finger_fmu/core/finger_core.c"],
            depends=["src/finger_fmu/core/finger_types.h", "src/finger_fmu/core/sdirk4.h",
                     "src/finger_fmu/core/exit_guard.h"],
            define_macros=[("FINGER_CORE_PYINIT", "1")],
            extra_compile_args=["-O2", "-std=c99"],
            libraries=["m"],
        )
    ]
)
