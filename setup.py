"""Builds the compiled finger core; all metadata is in pyproject.toml."""
from pathlib import Path

from setuptools import Extension, setup

CORE = Path("src/finger_fmu/core")

setup(
    ext_modules=[
        Extension(
            "finger_fmu.core._core",
            sources=["src/finger_fmu/core/finger_core.c"],
            depends=sorted(str(h) for h in CORE.rglob("*.h")),  # every header: an edited module recompiles
            define_macros=[("FINGER_CORE_PYINIT", "1")],
            extra_compile_args=["-O3", "-std=c99"],  # -O3: vectorised solves; no fast-math, results stay IEEE
            libraries=["m"],
        )
    ]
)
