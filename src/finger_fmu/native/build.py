"""Build the native FMUs, one per registered model (models/registry.py: Finger.fmu, TorqueProfile.fmu,
Object.fmu), whose binaries are plain C, no Python in the host.

Each FMU is made from its pythonfmu twin's modelDescription (the same variables, value references, units, start
values, descriptions and default experiment; its own GUID, generation tool, the capabilities the C layer adds
and the SourceFiles) and from the C sources (NativeModel.of): the FMI 2.0 layer of native/c/, the shared C of
clib/ (the text helpers, the state codec, the EXPORT macro), the model's own C of models/<room>/c/ (the same
files its Python binding's library is compiled from) and its value-reference mapping models/<room>/fmi2.c (as
<room>_fmi2.c), the header generated from the model's tables (codegen.py) and the FMI 2.0 headers of fmpy.  All
of them travel in sources/, so a host can compile the FMU for its own platform; binaries/<platform>/ holds one
library per toolchain found, compiled with the package's CFLAGS (clib/libraries.py).

This builds the native FMUs only; build.py orchestrates (the pythonfmu FMUs first, whose descriptions this
takes, then these, then the SSPs over each build).
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
import zipfile
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

from .. import __version__
from ..clib.libraries import CFLAGS
from ..guid import with_guid
from ..models.registry import MODELS as REGISTERED
from ..models.registry import SHARED_HEADERS, SHARED_SOURCES, Model
from . import codegen

PACKAGE_DIR = Path(__file__).resolve().parents[1]
LAYER = ("native/c/fmi2_layer.c", "native/c/fmi2_layer.h")  # the FMI 2.0 layer every native FMU shares
FMI_HEADERS = ("fmi2Functions.h", "fmi2FunctionTypes.h", "fmi2TypesPlatform.h")
EXPORTS = "{ global: fmi2*; local: *; };\n"  # ELF: the library exports the FMI functions only


@dataclass(frozen=True)
class Toolchain:
    """A C compiler for one FMI platform: the command, the library's extension, extra flags."""

    platform: str
    cc: str
    ext: str
    flags: tuple = ()

    def available(self) -> bool:
        return shutil.which(self.cc) is not None

    def describe(self, model) -> str:
        """The compiler, its version and the command line of compile_binary (for the FMU's documentation)."""
        r = subprocess.run([self.cc, "-dumpfullversion", "-dumpversion"], capture_output=True, text=True)
        version = r.stdout.strip() or "version unknown"
        return f"{self.cc} {version}: {' '.join([*CFLAGS, '-shared', *self.flags, *model.sources, '-lm'])}"


LINUX64 = Toolchain("linux64", "gcc", "so", ("-fPIC", "-Wl,--no-undefined"))
# mingw-w64's C99 isfinite/isnan/isinf macros convert their argument to float: -Wfloat-conversion there is
# its headers', not ours (complex-to-real and integer conversions stay errors)
WIN64 = Toolchain("win64", "x86_64-w64-mingw32-gcc", "dll", ("-static-libgcc", "-Wno-float-conversion"))
TOOLCHAINS = (LINUX64, WIN64)


# the headers made at build time: the Finger's from its tables and the pythonfmu description, every other model's
# <room>_vars.h from its room's tables (codegen.tables_header)
GENERATED = {"Finger": ("finger_vars.h", codegen.finger_header)}


@dataclass(frozen=True)
class NativeModel:
    """What one native FMU is made of: its registry entry, its C files {name in sources/: path in the package}
    (the compiled ones listed in SourceFiles), the generated header and the capabilities the native layer adds
    to the pythonfmu description."""

    model: Model
    files: dict = field(default_factory=dict)

    @property
    def name(self) -> str:
        return self.model.name

    @property
    def sources(self) -> tuple:
        """What is compiled, as named in sources/: the layer, the shared C, the model's C, its mapping."""
        return tuple(n for n in self.files if n.endswith(".c"))

    @property
    def capabilities(self) -> dict:
        return self.model.capabilities

    def generated(self, model_description: bytes, guid: str) -> dict:
        if self.name in GENERATED:
            header, make = GENERATED[self.name]
            return {header: make(model_description, guid)}
        return {f"{self.model.room}_vars.h": codegen.tables_header(self.model, model_description, guid)}

    @classmethod
    def of(cls, model: Model) -> NativeModel:
        """Its files: the layer and the shared C flat in sources/, the model's c/ as it is laid out there, the
        mapping as <room>_fmi2.c."""
        room_c = f"{model.folder}/c/"
        files = {Path(f).name: f for f in (*LAYER, *SHARED_SOURCES, *SHARED_HEADERS)}
        files.update({f[len(room_c) :]: f for f in (*model.library, *model.headers) if f not in model.library_only})
        files[f"{model.room}_fmi2.c"] = f"{model.folder}/fmi2.c"
        return cls(model, files)


MODELS = tuple(NativeModel.of(m) for m in REGISTERED)


def fmi_headers_dir() -> Path:
    """fmpy's copy of the FMI 2.0 headers (the 'fmu' extra)."""
    try:
        import fmpy
    except ImportError as e:
        raise RuntimeError("the native FMUs need the FMI 2.0 headers of fmpy: pip install 'finger-fmu[fmu]'") from e
    return Path(fmpy.__file__).parent / "c-code"


def native_model_description(pythonfmu_xml: bytes, model: NativeModel) -> bytes:
    """The native FMU's modelDescription: the pythonfmu one with the native generation tool, capabilities,
    SourceFiles and a GUID that is a hash of the description."""
    root = ET.fromstring(pythonfmu_xml)
    root.set("generationTool", f"finger-fmu {__version__} (native C)")
    cs = root.find("CoSimulation")
    assert cs is not None  # pythonfmu writes it
    cs.set("needsExecutionTool", "false")
    for key, value in model.capabilities.items():
        cs.set(key, value)
    files = ET.SubElement(cs, "SourceFiles")
    for name in model.sources:
        ET.SubElement(files, "File", name=name)
    return with_guid(root, "finger-fmu-native:")


def guid_of(model_description: bytes) -> str:
    return ET.fromstring(model_description).attrib["guid"]


def write_sources(model: NativeModel, model_description: bytes, dest: Path) -> list:
    """Write everything the model's binary is compiled from into dest; returns the relative paths."""
    files = {name: (PACKAGE_DIR / path).read_bytes() for name, path in model.files.items()}
    for name in FMI_HEADERS:
        files[name] = (fmi_headers_dir() / name).read_bytes()
    files.update({n: t.encode() for n, t in model.generated(model_description, guid_of(model_description)).items()})
    for name, data in files.items():
        (dest / name).parent.mkdir(parents=True, exist_ok=True)
        (dest / name).write_bytes(data)
    return sorted(files)


def compile_binary(sources: Path, model: NativeModel, toolchain: Toolchain, out: Path) -> str:
    """Compile the model's SourceFiles in sources/ into the library out; returns the compiler's
    warnings (empty when clean); raises RuntimeError with its output when it fails."""
    out.parent.mkdir(parents=True, exist_ok=True)
    link = list(toolchain.flags)
    if toolchain.ext == "so":
        script = out.parent / "exports.map"
        script.write_text(EXPORTS)
        link.append(f"-Wl,--version-script={script}")
    cmd = [toolchain.cc, *CFLAGS, "-shared", *link, "-o", str(out), *(str(sources / s) for s in model.sources), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise RuntimeError(f"{toolchain.cc} could not build {model.name} for {toolchain.platform}:\n{r.stderr}")
    return r.stderr


def _zip(path: Path, members: dict) -> None:
    """Write the archive with fixed timestamps, so that the same inputs give the same bytes."""
    tmp = path.with_suffix(".tmp")
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for name in sorted(members):
            info = zipfile.ZipInfo(name, date_time=(2024, 1, 1, 0, 0, 0))
            info.external_attr = 0o644 << 16
            z.writestr(info, members[name], zipfile.ZIP_DEFLATED)
    tmp.replace(path)


def build_model(
    model: NativeModel, pythonfmu_xml: bytes, dest: Path, description_dir: Path | None = None, toolchains=TOOLCHAINS
) -> Path:
    """dest/<name>.fmu with a binary for every available toolchain and the sources."""
    xml = native_model_description(pythonfmu_xml, model)
    usable = [t for t in toolchains if t.available()]
    if not usable:
        raise RuntimeError(f"no C compiler for {model.name}: none of {[t.cc for t in toolchains]} is installed")
    with tempfile.TemporaryDirectory(prefix="finger_fmu_native_") as folder:
        tmp = Path(folder)
        names = write_sources(model, xml, tmp / "sources")
        members = {"modelDescription.xml": xml}
        members.update({f"sources/{n}": (tmp / "sources" / n).read_bytes() for n in names})
        libs = {t: tmp / "binaries" / t.platform / f"{model.name}.{t.ext}" for t in usable}
        with ThreadPoolExecutor(len(libs)) as pool:
            warnings = list(pool.map(lambda t: compile_binary(tmp / "sources", model, t, libs[t]), usable))
        for t, text in zip(usable, warnings):
            if text:
                print(f"{t.cc} ({model.name}, {t.platform}):\n{text}", file=sys.stderr)
        members.update({f"binaries/{t.platform}/{p.name}": p.read_bytes() for t, p in libs.items()})
        dest.mkdir(parents=True, exist_ok=True)
        fmu = dest / f"{model.name}.fmu"
        _zip(fmu, members)
        from .. import fmu_docs

        compiled = {f"{t.platform}/{model.name}.{t.ext}": t.describe(model) for t in usable}
        _zip(fmu, {**members, **fmu_docs.members(model.name, "native", fmu, compiled)})  # run on the FMU just written
    if description_dir is not None:
        description_dir.mkdir(parents=True, exist_ok=True)
        (description_dir / f"{model.name}.xml").write_bytes(xml)
    return fmu


def build_native(dest, pythonfmu_fmus: dict, description_dir=None, toolchains=TOOLCHAINS) -> dict:
    """Build the native FMU of every registered model into dest; returns {name: path}.

    pythonfmu_fmus: {name: path} of the pythonfmu build to take the descriptions from (build.py builds them
    first).  description_dir: where to write the native modelDescriptions (default: nowhere).  toolchains: the
    compilers to try; a platform whose compiler is missing is left out of the FMU.
    """
    dest = Path(dest)
    desc = Path(description_dir) if description_dir is not None else None
    descriptions = {}
    for name, path in pythonfmu_fmus.items():
        with zipfile.ZipFile(path) as z:
            descriptions[name] = z.read("modelDescription.xml")
    return {m.name: build_model(m, descriptions[m.name], dest, desc, toolchains) for m in MODELS}
