"""Builds the compiled libraries (the finger core with the Finger model, the TorqueProfile and Object models, the
result CSV writer, the pythonfmu exit guard), each an extension module loaded with ctypes; all metadata is in
pyproject.toml."""
from pathlib import Path

from setuptools import Extension, setup

CORE = Path("src/finger_fmu/core")
PROFILE = Path("src/finger_fmu/profile")
OBJECT = Path("src/finger_fmu/object")
CSV_TEXT = Path("src/finger_fmu/csv_text")

setup(
    ext_modules=[
        Extension(  # the finger core and the Finger's C model, the files the native Finger.fmu includes
            "finger_fmu.core._core",
            sources=[str(CORE / "finger_core.c"), str(CORE / "finger_model.c"), str(PROFILE / "fl_text.c")],
            # every header: an edited module or table recompiles
            depends=sorted(str(h) for h in CORE.rglob("*.h")) + [str(PROFILE / "fl_text.h")],
            include_dirs=[str(PROFILE)],  # fl_text.h
            define_macros=[("FINGER_CORE_PYINIT", "1"), ("FG_LIBRARY", "1")],
            # -O3: vectorised solves; no fast-math, results stay IEEE.  -Werror=conversion: the complex-step
            # instantiation of the bond graph (finger_core.c) must never drop an imaginary part silently
            extra_compile_args=["-O3", "-std=c99", "-Werror=conversion"],
            libraries=["m"],
        ),
        Extension(  # the TorqueProfile model, the same files and FP flags as the native TorqueProfile.fmu
            "finger_fmu.profile._profile",
            sources=[str(PROFILE / n) for n in ("fl_text.c", "torque_profile.c", "tq_model.c", "tq_library.c")],
            depends=sorted(str(h) for h in PROFILE.glob("*.h")) + [str(CORE / "state_codec.h")],
            include_dirs=[str(CORE)],  # state_codec.h, the byte codec of every model's state
            define_macros=[("TQ_LIBRARY", "1")],
            extra_compile_args=["-O2", "-std=c99", "-ffp-contract=off"],
            libraries=["m"],
        ),
        Extension(  # the Object model, the same files and FP flags as the native Object.fmu
            "finger_fmu.object._object",
            sources=[str(PROFILE / "fl_text.c")] + [str(OBJECT / n) for n in ("ob_model.c", "ob_library.c")],
            depends=sorted(str(h) for h in OBJECT.glob("*.h")) + [str(PROFILE / "fl_text.h"), str(CORE / "state_codec.h")],
            include_dirs=[str(PROFILE), str(CORE)],  # fl_text.h, state_codec.h
            define_macros=[("OB_LIBRARY", "1")],
            extra_compile_args=["-O2", "-std=c99", "-ffp-contract=off"],
            libraries=["m"],
        ),
        Extension(  # the result CSV writer over the vendored Ryu (csv_text/ryu, not -Wconversion clean)
            "finger_fmu.csv_text._csv_text",
            sources=[str(CSV_TEXT / "csv_text.c")],
            depends=sorted(str(h) for h in CSV_TEXT.glob("ryu/*")),
            include_dirs=[str(CSV_TEXT)],  # "ryu/…" as Ryu includes its own files
            define_macros=[("CSV_TEXT_PYINIT", "1")],
            extra_compile_args=["-O3", "-std=c99"],
        ),
        Extension(  # what both pythonfmu FMUs carry against pythonfmu 0.7.0's exit crash (exit_guard.py)
            "finger_fmu._exit_guard",
            sources=["src/finger_fmu/exit_guard.c"],
            define_macros=[("FP_GUARD_PYINIT", "1")],
            extra_compile_args=["-O2", "-std=c99"],
        ),
    ]
)
