"""The contract between the compiled finger core and its ctypes binding: the layout the library exports,
typed calls, and the arrays the core works on, which are never replaced."""

import ctypes

import numpy as np
import pytest

from finger_fmu.models.finger import binding as core
from finger_fmu.models.finger.binding import LIB, FpParams, contract_problems
from finger_fmu.models.finger.pair import FingerPair


def mirror(fields):
    """A ctypes mirror of fp_params with the given (name, type) fields."""
    return type("Mirror", (ctypes.Structure,), {"_fields_": fields})


def test_the_binding_matches_the_library_field_by_field():
    assert contract_problems(LIB) == []
    name, offset, size = ctypes.c_char_p(), ctypes.c_long(), ctypes.c_long()
    names = []
    while LIB.fp_param_field(len(names), ctypes.byref(name), ctypes.byref(offset), ctypes.byref(size), None):
        names.append(name.value.decode())
        assert (offset.value, size.value) == (getattr(FpParams, names[-1]).offset, getattr(FpParams, names[-1]).size)
    assert names == [n for n, _ in FpParams._fields_] and len(names) > 30


def test_a_mirror_that_differs_only_in_order_or_name_is_caught():
    """Same size, so a check of sizeof alone passes: the fields' names and offsets do not."""
    fields = list(FpParams._fields_)
    swapped = fields[:]
    swapped[3], swapped[4] = swapped[4], swapped[3]  # K_t and R_t: the same type, so the same size and offsets
    assert ctypes.sizeof(mirror(swapped)) == ctypes.sizeof(FpParams)
    problems = contract_problems(LIB, params=mirror(swapped))
    assert problems and all("fp_params field 3" in p or "fp_params field 4" in p for p in problems)
    assert "('K_t', " in problems[0] and "('R_t', " in problems[0]
    renamed = [("tolerance" if n == "rtol" else n, t) for n, t in fields]
    assert any("'rtol'" in p and "'tolerance'" in p for p in contract_problems(LIB, params=mirror(renamed)))
    assert fields[-1][0] == "h_max"
    shorter = fields[:-1] + [("h_max", ctypes.c_float), ("pad", ctypes.c_float)]  # the size kept
    assert ctypes.sizeof(mirror(shorter)) == ctypes.sizeof(FpParams)
    problems = contract_problems(LIB, params=mirror(shorter))
    assert any(f"field {len(fields) - 1} " in p and "'h_max'" in p for p in problems)
    assert any(f"field {len(fields)} " in p and "library None" in p for p in problems)
    blocks = {
        "X_R": core.X_R,
        "X_ROT": core.X_ROT,
        "X_THETA": core.X_THETA,
        "X_V": core.X_V,
        "X_W": [i + 1 for i in core.X_W],
    }
    assert contract_problems(LIB, blocks=blocks) == [f"state block X_W: library {core.X_W}, binding {blocks['X_W']}"]


def test_calls_are_typed():
    """A wrong argument is refused by ctypes before the core could read it as something else."""
    f = FingerPair()
    with pytest.raises(ctypes.ArgumentError):
        LIB.fp_rhs(ctypes.addressof(f._struct), 0, 0, 0, 0)  # addresses as plain integers
    with pytest.raises(ctypes.ArgumentError):
        LIB.fp_initial_state(f._p, np.zeros(core.NX))  # an array, not a pointer to its doubles
    with pytest.raises(ctypes.ArgumentError):
        LIB.fp_reset_work(f._ptr[0])  # doubles where fp_work is
    with pytest.raises(ValueError, match=f"a state holds {core.NX} values"):
        f.rhs(np.zeros(10))


def test_the_input_arrays_cannot_be_rebound():
    """`pair.u = values` copies into the buffer the core reads (a rebinding would leave the core reading the old
    array: the new inputs silently ignored); a wrong shape and the model's own outputs are refused."""
    direct, assigned = FingerPair(), FingerPair()
    u, x = assigned.u, assigned.x
    tau = [1e-3, 2.5e-4, 5e-5] + [0.0] * (core.NU - 3)  # tau_A, the rest of the inputs zero
    direct.u[:] = tau
    assigned.u = tau
    assert assigned.u is u and list(u) == tau
    for _ in range(20):
        direct.advance(1e-3)
        assigned.advance(1e-3)
    assert np.array_equal(assigned.out, direct.out) and assigned.out[0] != FingerPair().out[0]
    with pytest.raises(ValueError, match=rf"FingerPair.u holds {core.NU} values in place .* got shape \(3,\)"):
        assigned.u = np.zeros(3)
    with pytest.raises(ValueError, match=f"FingerPair.x holds {core.NX} values"):
        assigned.x = 0.0
    with pytest.raises(AttributeError, match="FingerPair.out is written by the model only"):
        assigned.out = np.zeros(core.N_OUT)
    assigned.x = direct.x  # copied in: the core's pointer stays valid
    assert assigned.x is x and np.array_equal(x, direct.x) and x is not direct.x
    with pytest.raises(ValueError, match=f"du holds the {core.NU} inputs' derivatives"):
        assigned.advance(1e-3, du=np.zeros(3))


def _expected_struct(p) -> FpParams:
    """fp_params as the model means it, written out from the parameter table: links 1A 2A 3A 1P 2P 3P, Table 1's
    cuboid inertias, like -> c = +1, the capsule radius rho = min(t_y, t_z) / 2, stops on where a joint's own
    switch or anatomical_limits is."""
    s = FpParams()
    both = lambda name: np.concatenate([p[f"{name}_A"], p[f"{name}_P"]])  # noqa: E731
    s.mass[:], s.length[:], s.K_t[:], s.R_t[:] = both("M"), both("l_x"), both("K_t"), both("R_t")
    for b, row in enumerate(np.concatenate([p.inertia("A"), p.inertia("P")])):
        s.inertia[b][:] = row
    for j, (k, r) in enumerate(zip(both("k_r"), both("R_r"))):
        s.k_r[j][:], s.R_r[j][:] = k, r
    for i in range(3):
        s.K_S[i][:], s.R_S[i][:] = p["K_S"][i], p["R_S"][i]
        s.r_A[i][:], s.r_P[i][:] = p["r_pulley_A"][i], p["r_pulley_P"][i]
        s.c[i] = 1.0 if p["like"][i] else -1.0
        for name in ("T0_S", "one_way", "mu_S", "wrap_S", "dwrap_S"):
            getattr(s, name)[i][:] = p[name][i]
    s.eps_F, s.v_eps = float(p["eps_F_S"]), float(p["v_eps_S"])
    s.stop[:] = both("stop") | bool(p["anatomical_limits"])
    s.object = int(p["object"]) if float(p["object"]) in (0.0, 1.0, 2.0, 3.0) else 0
    s.R_O, s.phi_O = float(p["R_O"]), float(p["phi_O"])
    s.k_c, s.R_c, s.mu_c, s.v_eps_c = (float(p[n]) for n in ("k_c", "R_c", "mu_c", "v_eps_c"))
    s.rho[:] = 0.5 * np.minimum(both("t_y"), both("t_z"))
    s.theta_min[:], s.theta_max[:] = both("theta_min"), both("theta_max")
    s.k_stop[:], s.R_stop[:], s.theta0[:] = both("k_stop"), both("R_stop"), both("theta0")
    s.base[0][:], s.base[1][:] = p["r_base_A"], p["r_base_P"]
    s.gravity[:] = p["g"]
    s.rtol, s.atol, s.h_max = float(p["rtol"]), float(p["atol"]), float(p["h_max"])
    return s


def to_struct(p) -> FpParams:
    """fp_params_from of p's values, each parameter found where the table puts it (params.FIRST_ELEMENT)."""
    from finger_fmu.models.finger.tables import FIRST_ELEMENT

    names = []
    while (name := LIB.fp_at_name(len(names))) is not None:
        names.append(name.decode())
    at = (ctypes.c_int * len(names))(*(FIRST_ELEMENT[n] for n in names))
    s = FpParams()
    LIB.fp_params_from(np.ascontiguousarray(p.vector()).ctypes.data_as(core.DOUBLES), at, ctypes.byref(s))
    return s


def test_the_core_makes_its_parameters_from_the_table_as_the_model_means_them():
    """fp_params_from (the model's one conversion) over the paper's values and 60 random sets, each value
    within its range, Booleans both ways, the object codes 0..3 and a refused one: bit for bit the struct
    written out from the table; and where the model takes them, the struct it made is that one."""
    from finger_fmu.models.finger.tables import PARAMETERS, FingerParams

    rng = np.random.default_rng(1)
    for case in range(61):
        p = FingerParams()
        if case:
            for spec in PARAMETERS:
                if spec.check == "boolean":
                    p[spec.name] = rng.random(spec.shape) < 0.5
                else:
                    p[spec.name] = rng.uniform(max(spec.low, -1.0), min(spec.high, 1.0), spec.shape)
            p["object"] = case % 5 if case % 5 < 4 else 2.5  # 2.5: refused by the checks, no object here
        assert bytes(to_struct(p)) == bytes(_expected_struct(p)), case
        if case % 5 != 4:
            assert bytes(FingerPair(p)._struct) == bytes(_expected_struct(p)), case
