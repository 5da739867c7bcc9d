"""A design study: the TOML file, its parameters (grid, list, random, Latin hypercube) and its cases.

A parameter is named "Instance.variable": an FMI scalar ("Finger.K_S[1,2]", "TorqueProfile.kind[1]") or
a whole array, all its elements ("Finger.K_S" = the six K_S[i,j]).  A fixed array takes a scalar (every
element) or nested lists broadcast to its shape; a varied one a scalar per case, set on every element.
A varied entry overrides a fixed one on the elements both name; two fixed or two varied entries may not
share an element.  [scenario] rtol and atol are the integrator's tolerances of every case (Finger.rtol,
Finger.atol), by default the FMU's own (the accurate ones); every case passes them.  The case id is a hash
of everything a case's run depends on.
"""

from __future__ import annotations

import difflib
import hashlib
import itertools
import json
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..scenarios import PAPER

INSTANCES = ("TorqueProfile", "Finger")  # the paper scenario: TorqueProfile.tau[i] -> Finger.tau_A[i]
RECORD = "Finger"
METHODS = ("grid", "list", "random", "lhs")
SETTABLE = ("parameter", "input")
TOLERANCES = ("rtol", "atol")  # [scenario] keys: Finger's integrator tolerances for every case
_COERCE = {"Real": float, "Integer": int, "Boolean": bool, "String": str}


@dataclass(frozen=True)
class Case:
    """One run: its id, the varied values by column, and the start values of every instance."""

    id: str
    values: dict  # column (the study's name of a varied parameter) -> value
    start_values: dict  # instance -> {FMI variable: value}, fixed and varied


@dataclass(frozen=True)
class Study:
    """A parsed study: the scenario, the columns of the varied parameters (name -> FMI type), the cases."""

    text: str
    stop_time: float
    step_size: float
    tolerances: dict  # Finger's integrator tolerance -> the value every case passes, None where [vary] sets it
    columns: dict
    series: tuple  # Finger variables kept as time series
    series_every: int
    cases: tuple
    fingerprint: str  # hash of what all cases share: results of another fingerprint are another study


def model_variables(fmus: dict) -> dict:
    """{instance: {variable name: fmpy ScalarVariable}} of the FMUs (paths to .fmu or modelDescription .xml)."""
    from fmpy import read_model_description

    return {name: {v.name: v for v in read_model_description(str(fmus[name])).modelVariables} for name in INSTANCES}


def load_study(path, fmus: dict) -> Study:
    """Read and expand the study file at path against the variables of fmus ({instance: path})."""
    if sys.version_info >= (3, 11):
        import tomllib
    else:  # the 'sweep' extra installs tomli there
        import tomli as tomllib

    text = Path(path).read_text()
    try:
        return parse_study(tomllib.loads(text), model_variables(fmus), text, builds(fmus))
    except ValueError as e:  # tomllib's TOMLDecodeError too
        raise ValueError(f"{path}: {e}") from None


def builds(fmus: dict) -> dict:
    """{instance: a hash of the code its FMU carries (binaries, sources, resources)} (.fmu paths only)."""
    import hashlib
    import zipfile

    out = {}
    for name, path in fmus.items():
        if str(path).endswith(".fmu"):
            h = hashlib.sha256()
            with zipfile.ZipFile(path) as z:
                for member in sorted(n for n in z.namelist() if n.startswith(("binaries/", "sources/", "resources/"))):
                    h.update(member.encode())
                    h.update(z.read(member))
            out[name] = h.hexdigest()[:16]
    return out


def parse_study(doc: dict, variables: dict, text: str = "", fmu_builds: dict | None = None) -> Study:
    """The study of a parsed TOML document; ValueError names what is wrong.

    fmu_builds (see builds()) enters the fingerprint: results of other FMU code are another study."""
    unknown = set(doc) - {"scenario", "fixed", "vary", "results"}
    if unknown:
        raise ValueError(f"unknown tables {sorted(unknown)}: a study has [scenario], [fixed], [vary], [results]")
    scenario = dict(doc.get("scenario", {}))
    stop_time = _seconds("stop_time", scenario.pop("stop_time", 5.0))
    step_size = _seconds("step_size", scenario.pop("step_size", 1e-3))
    given = {key: scenario.pop(key) for key in TOLERANCES if key in scenario}
    if scenario:
        raise ValueError(f"unknown [scenario] keys {sorted(scenario)}: it has stop_time, step_size, rtol and atol")
    if not (stop_time > 0.0 and step_size > 0.0 and math.isfinite(stop_time / step_size)):
        raise ValueError(f"stop_time = {stop_time} s and step_size = {step_size} s must be finite and > 0")

    fixed = _fixed(_flatten(doc.get("fixed", {})), variables)
    vary = dict(doc.get("vary", {}))
    method = vary.pop("method", "grid")
    if method not in METHODS:
        raise ValueError(f"[vary] method = {method!r} is not one of {METHODS}")
    samples, seed = vary.pop("samples", None), vary.pop("seed", 0)
    if samples is not None and method in ("grid", "list"):
        raise ValueError(f"[vary] samples is for the methods random and lhs, not {method!r}")
    specs = _flatten(vary.pop("parameters", {}))
    if vary:
        raise ValueError(f"unknown [vary] keys {sorted(vary)}: it has method, samples, seed and [vary.parameters]")
    targets = _varied(specs, variables)
    tolerances = _tolerances(given, fixed, targets, variables)
    columns = {name: variables[keys[0][0]][keys[0][1]].type for name, keys in targets.items()}
    rows = sample(method, specs, samples, seed)
    series, series_every = _series(dict(doc.get("results", {})), variables)

    shared = {
        "fixed": sorted([*k, v] for k, v in fixed.items()),
        "varied": sorted(columns),
        "stop_time": stop_time,
        "step_size": step_size,
        "series": series,
        "series_every": series_every,
        "builds": dict(sorted((fmu_builds or {}).items())),
    }
    cases, ids = [], set()
    for row in rows:
        values = {name: _coerce(name, columns[name], v) for name, v in zip(specs, row)}
        start = dict(fixed)
        for name, v in values.items():
            start.update((key, v) for key in targets[name])
        start_values: dict = {inst: {} for inst in INSTANCES}
        for (inst, var), v in sorted(start.items()):
            start_values[inst][var] = v
        case_id = _hash({"start_values": start_values, "stop_time": stop_time, "step_size": step_size})
        if case_id not in ids:  # the same values twice are one case
            ids.add(case_id)
            cases.append(Case(case_id, values, start_values))
    return Study(text, stop_time, step_size, tolerances, columns, series, series_every, tuple(cases), _hash(shared))


def _seconds(key: str, value) -> float:
    """A time of [scenario] (s) as a float; ValueError naming the key for anything but a number."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"[scenario] {key} = {value!r} is not a number (s)")
    return float(value)


def _tolerances(given: dict, fixed: dict, targets: dict, variables: dict) -> dict:
    """{tolerance: value} every case passes: [scenario]'s, else a [fixed] entry's, else the FMU's start value;
    None where [vary] sets it.  The values go into fixed; ValueError if [scenario] and an entry both set one."""
    varied = {key for keys in targets.values() for key in keys}
    out = {}
    for name in TOLERANCES:
        key = (RECORD, name)
        if name not in variables[RECORD]:
            if name in given:
                raise ValueError(f"[scenario] {name}: {RECORD} has no parameter {name!r}")
            continue
        if name in given:
            if key in fixed or key in varied:
                raise ValueError(
                    f"[scenario] {name} and an entry of [{'vary' if key in varied else 'fixed'}] both "
                    f"set {RECORD}.{name}: give one"
                )
            value = given[name]
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 < value < math.inf:
                raise ValueError(f"[scenario] {name} = {value!r} must be a number > 0")
            fixed[key] = float(value)
        elif key not in fixed and key not in varied:
            fixed[key] = float(variables[RECORD][name].start)  # the FMU's accurate default, passed explicitly
        out[name] = None if key in varied else fixed[key]
    return out


def _fixed(entries: dict, variables: dict) -> dict:
    """{(instance, variable): value} of the [fixed] entries; no element twice."""
    fixed = {}
    for name, value in entries.items():
        for key, v in _broadcast(name, value, variables).items():
            if key in fixed:
                raise ValueError(f"{name}: {'.'.join(key)} is already fixed by another entry")
            fixed[key] = v
    return fixed


def _varied(specs: dict, variables: dict) -> dict:
    """{study name: [(instance, variable), ...]} of the varied parameters; no element twice."""
    targets: dict = {}
    seen: set = set()
    for name in specs:
        keys = list(_elements(name, variables))
        shared = seen.intersection(keys)
        if shared:
            raise ValueError(f"{name}: {'.'.join(sorted(shared)[0])} is already varied by another entry")
        seen.update(keys)
        targets[name] = keys
    return targets


def _series(results: dict, variables: dict) -> tuple:
    """(Finger variables kept as time series, every how many communication points) of [results]."""
    series = tuple(n for name in results.pop("series", []) for _, n in _lookup(f"{RECORD}.{name}", variables))
    recorded = [n for n in series if variables[RECORD][n].causality not in ("input", "output")]
    if recorded:
        raise ValueError(f"[results] series: {recorded} are not inputs or outputs of {RECORD}")
    every = int(results.pop("series_every", 1))
    if results:
        raise ValueError(f"unknown [results] keys {sorted(results)}: it has series and series_every")
    if every < 1:
        raise ValueError(f"series_every = {every} must be >= 1")
    return series, every


def sample(method: str, specs: dict, samples, seed) -> list:
    """The rows of values (one per case, in the order of specs) of a grid, list, random or lhs study."""
    if not specs:
        return [()]
    if method in ("grid", "list"):
        lists = [_values(name, spec) for name, spec in specs.items()]
        if method == "grid":
            return list(itertools.product(*lists))
        if len({len(v) for v in lists}) > 1:
            raise ValueError(f"method 'list' zips the lists: their lengths {[len(v) for v in lists]} differ")
        return list(zip(*lists))
    if not isinstance(samples, int) or samples < 1:
        raise ValueError(f"method {method!r} needs samples = a whole number >= 1 (got {samples!r})")
    rng = np.random.default_rng(seed)
    if method == "random":
        u = rng.random((samples, len(specs)))
    else:  # Latin hypercube: per dimension one sample in each of the n strata, strata shuffled independently
        u = (np.column_stack([rng.permutation(samples) for _ in specs]) + rng.random((samples, len(specs)))) / samples
    cols = [_from_unit(name, spec, u[:, j]) for j, (name, spec) in enumerate(specs.items())]
    return list(zip(*cols))


def _values(name: str, spec) -> list:
    """A grid/list parameter: a list of values or {low, high, num, scale = "linear" | "log"}."""
    if isinstance(spec, list) and spec:
        return spec
    if isinstance(spec, dict) and set(spec) <= {"low", "high", "num", "scale"} and {"low", "high", "num"} <= set(spec):
        low, high, num, scale = spec["low"], spec["high"], int(spec["num"]), spec.get("scale", "linear")
        if scale == "log":
            return np.geomspace(low, high, num).tolist()
        if scale == "linear":
            return np.linspace(low, high, num).tolist()
        raise ValueError(f"{name}: scale = {scale!r} is not 'linear' or 'log'")
    raise ValueError(f"{name}: give a non-empty list of values or {{low, high, num[, scale]}} (got {spec!r})")


def _from_unit(name: str, spec, u: np.ndarray) -> list:
    """A random/lhs parameter from u in [0, 1): {low, high[, scale]} or {choices = [...]}."""
    if isinstance(spec, dict) and set(spec) == {"choices"} and isinstance(spec["choices"], list) and spec["choices"]:
        choices = spec["choices"]
        return [choices[min(int(x * len(choices)), len(choices) - 1)] for x in u]
    if isinstance(spec, dict) and {"low", "high"} <= set(spec) <= {"low", "high", "scale"}:
        low, high, scale = float(spec["low"]), float(spec["high"]), spec.get("scale", "linear")
        if scale == "log":
            if not 0.0 < low <= high:
                raise ValueError(f"{name}: a log scale needs 0 < low <= high")
            return np.exp(np.log(low) + u * (np.log(high) - np.log(low))).tolist()
        if scale == "linear":
            return (low + u * (high - low)).tolist()
        raise ValueError(f"{name}: scale = {scale!r} is not 'linear' or 'log'")
    raise ValueError(f"{name}: give {{low, high[, scale]}} or {{choices = [...]}} for sampling (got {spec!r})")


def _flatten(table: dict) -> dict:
    """{"Finger": {"K_S": v}} (a TOML table per instance) as {"Finger.K_S": v}; quoted keys pass through."""
    out = {}
    for key, value in table.items():
        if key in INSTANCES and isinstance(value, dict):
            out.update({f"{key}.{k}": v for k, v in value.items()})
        else:
            out[key] = value
    return out


def _lookup(name: str, variables: dict) -> dict:
    """{(instance, variable): index tuple (1-based; () for a scalar)} of a study name; ValueError if unknown."""
    inst, _, var = name.partition(".")
    if inst not in variables:
        raise ValueError(f"{name}: a name is 'Instance.variable' with Instance one of {INSTANCES}")
    names = variables[inst]
    if var in names:
        return {(inst, var): ()}
    found = {
        (inst, n): tuple(int(i) for i in n[len(var) + 1 : -1].split(","))
        for n in names
        if n.startswith(var + "[") and re.fullmatch(r"\[\d+(,\d+)*\]", n[len(var) :])
    }
    if not found:
        close = difflib.get_close_matches(var, list(names) + sorted({n.split("[")[0] for n in names}), n=3)
        hint = f" (did you mean {' or '.join(close)}?)" if close else ""
        raise ValueError(f"{name}: {inst} has no variable or array {var!r}{hint}")
    return found


def _elements(name: str, variables: dict) -> dict:
    """_lookup of a name that may be set: parameters and unconnected inputs."""
    found = _lookup(name, variables)
    connected = {(b, vb) for _, _, b, vb in PAPER.connections}
    for inst, n in found:
        v = variables[inst][n]
        if v.causality not in SETTABLE or v.variability == "constant" or (inst, n) in connected:
            raise ValueError(
                f"{name}: {inst}.{n} ({v.causality}) cannot be set: only parameters and unconnected inputs can"
            )
    return found


def _broadcast(name: str, value, variables: dict) -> dict:
    """{(instance, variable): value} of a fixed entry: a scalar on every element, or arrays broadcast."""
    elements = _elements(name, variables)
    first = next(iter(elements))
    kind = variables[first[0]][first[1]].type
    shape = tuple(max(idx[d] for idx in elements.values()) for d in range(len(elements[first])))
    try:
        array = np.broadcast_to(np.asarray(value, dtype=object), shape)
    except ValueError:
        raise ValueError(f"{name}: the value {value!r} does not broadcast to the shape {shape}") from None
    return {key: _coerce(name, kind, array[tuple(i - 1 for i in idx)]) for key, idx in elements.items()}


def _coerce(name: str, kind: str, value):
    """A TOML value as the FMI type's Python type; ValueError if it is not one."""
    ok = {"Real": (int, float), "Integer": (int,), "Boolean": (bool,), "String": (str,)}[kind]
    if isinstance(value, bool) != (kind == "Boolean") or not isinstance(value, ok):
        if not (kind == "Integer" and isinstance(value, float) and value.is_integer()):
            raise ValueError(f"{name}: {value!r} is not a value of FMI type {kind}")
    return _COERCE[kind](value)


def _hash(obj) -> str:
    """16 hex digits of the SHA-256 of obj as canonical JSON (floats as repr: exact)."""
    return hashlib.sha256(json.dumps(obj, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:16]
