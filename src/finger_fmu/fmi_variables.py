"""pythonfmu variable types with the attributes FMI 2.0 has and pythonfmu leaves out."""
from pythonfmu import Real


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
