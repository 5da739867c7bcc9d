"""What the project's pythonfmu slaves share: the Real with a unit, and a base class that never trusts the host.

pythonfmu 0.7.0 turns every Python exception into fmi2Fatal, passes each message to the host's logger
as its printf format, and hands value references over as signed C ints (2**32 - 1 arrives as -1).
The base class escapes every message, checks every value reference against the model's variables and
answers a bad one with a logged error instead of an exception.

It is named Fmi2Slave on purpose: pythonfmu's binary finds the slave class of an FMU by the text
``class X(Fmi2Slave):`` in its module, so a slave module imports this class under that name.
"""
from pythonfmu import Boolean, Integer, Real, String
from pythonfmu import Fmi2Slave as _PythonFmuSlave
from pythonfmu.enums import Fmi2Status

# what a get of a bad value reference answers, per type
_PLACEHOLDER = {Real: float("nan"), Integer: 0, Boolean: False, String: ""}


class UnitReal(Real):
    """pythonfmu Real with the unit attribute (FMI 2.0 Real/@unit)."""

    def __init__(self, name, unit="", **kwargs):
        super().__init__(name, **kwargs)
        self.unit = unit

    def to_xml(self):
        node = super().to_xml()
        if self.unit:
            node.find("Real").set("unit", self.unit)
        return node


class Fmi2Slave(_PythonFmuSlave):
    """A pythonfmu slave whose log text is data and whose value references are checked."""

    def log(self, msg, status=Fmi2Status.ok, category=None, debug=None):
        """Log msg through the FMI logger; '%' is doubled, as the logger reads the message as a format."""
        super().log(str(msg).replace("%", "%%"), status, category)

    def bad_references(self, vrs, kind) -> list:
        """The value references in vrs that name no variable of type kind; each one is logged as an error."""
        n = len(self.vars)
        bad = [vr for vr in vrs if not (0 <= vr < n and isinstance(self.vars[vr], kind))]
        for vr in bad:
            unsigned = vr % 2**32
            what = f"is not a {kind.__name__}" if 0 <= vr < n else f"is outside 0..{n - 1}"
            self.log(f"value reference {unsigned} {what}: the call is ignored for it (check the host's "
                     "variable mapping against modelDescription.xml)", Fmi2Status.error)
        return bad

    def _get(self, vrs, kind, getter):
        if self.bad_references(vrs, kind):
            return [getter(vr) if 0 <= vr < len(self.vars) and isinstance(self.vars[vr], kind)
                    else _PLACEHOLDER[kind] for vr in vrs]
        return [getter(vr) for vr in vrs]

    def _set(self, vrs, values, kind, convert):
        self.bad_references(vrs, kind)
        for vr, value in zip(vrs, values):
            if 0 <= vr < len(self.vars) and isinstance(self.vars[vr], kind):
                var = self.vars[vr]
                if var.setter is None:
                    self.log(f"{var.name} (value reference {vr}) is a {var.causality.name} and cannot be set; the "
                             f"value {value} is ignored", Fmi2Status.error)
                else:
                    var.setter(convert(value))

    def get_real(self, vrs):
        return self._get(vrs, Real, lambda vr: float(self.vars[vr].getter()))

    def get_integer(self, vrs):
        return self._get(vrs, Integer, lambda vr: int(self.vars[vr].getter()))

    def get_boolean(self, vrs):
        return self._get(vrs, Boolean, lambda vr: bool(self.vars[vr].getter()))

    def get_string(self, vrs):
        return self._get(vrs, String, lambda vr: str(self.vars[vr].getter()))

    def set_real(self, vrs, values):
        self._set(vrs, values, Real, float)

    def set_integer(self, vrs, values):
        self._set(vrs, values, Integer, int)

    def set_boolean(self, vrs, values):
        self._set(vrs, values, Boolean, bool)

    def set_string(self, vrs, values):
        self._set(vrs, values, String, str)
