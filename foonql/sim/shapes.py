"""The shape table: which primitive body stands for an object label in the kitchen.

The table lives in ``shapes.json`` beside this module (documented in
docs/simulation.md) and can be replaced by any file of the same form. A label
is looked up as written, then through the aliases, then by its trailing words
(``cherry tomato`` -> ``tomato``) and without a plural ``s``; a label with no
entry gets the generic shape and an :class:`UnknownShapeWarning`.
"""

from __future__ import annotations

import json
import warnings
from dataclasses import dataclass, field
from importlib.resources import files
from pathlib import Path

from foonql.errors import SimulationError
from foonql.model import normalize_label

__all__ = [
    "ROLES",
    "KINDS",
    "ShapeSpec",
    "ShapeTable",
    "UnknownShapeWarning",
    "load_shape_table",
    "DEFAULT_SHAPES_PATH",
]

DEFAULT_SHAPES_PATH = Path(str(files(__package__) / "shapes.json"))
ROLES = ("container", "surface", "utensil", "ingredient", "pourable")
KINDS = ("box", "sphere", "cylinder", "round_container", "box_container", "spoon", "spheres")


class UnknownShapeWarning(UserWarning):
    """An object label with no entry in the shape table; a generic shape stands in."""


@dataclass(frozen=True, slots=True)
class ShapeSpec:
    """How one object label is built: a primitive kind, its sizes (m), mass (kg) and colour.

    ``size`` holds full extents for boxes, containers and spoons; ``radius``
    and ``height`` are used by spheres, cylinders and round containers.
    Pourable contents (``kind == "spheres"``) use ``count`` spheres of
    ``radius`` and ``mass`` each, starting in a ``container`` by default.
    """

    label: str
    kind: str
    role: str
    mass: float
    colour: tuple[float, float, float, float]
    size: tuple[float, float, float] = (0.0, 0.0, 0.0)
    radius: float = 0.0
    height: float = 0.0
    wall: float = 0.01
    segments: int = 12
    handle: float = 0.0
    count: int = 0
    friction: float = 0.5
    container: str | None = None
    generic: bool = field(default=False, compare=False)

    @property
    def is_container(self) -> bool:
        return self.role in ("container", "surface")

    @property
    def is_pourable(self) -> bool:
        return self.role == "pourable"

    @property
    def extent(self) -> tuple[float, float, float]:
        """Full extents (x, y, z) of the body's bounding box, in metres."""
        if self.kind in ("sphere", "spheres"):
            return (2 * self.radius,) * 3
        if self.kind in ("cylinder", "round_container"):
            return (2 * self.radius, 2 * self.radius, self.height)
        if self.kind == "spoon":
            return (self.size[0] + self.handle, self.size[1], self.size[2])
        return self.size

    @property
    def footprint_radius(self) -> float:
        """Radius of the circle the body covers on the table, in metres."""
        x, y, _ = self.extent
        return 0.5 * (x * x + y * y) ** 0.5


def _spec(label: str, entry: dict, generic: bool = False) -> ShapeSpec:
    kind = entry.get("kind")
    role = entry.get("role", "ingredient")
    if kind not in KINDS:
        raise SimulationError(f"shape of {label!r}: kind {kind!r} is not one of {', '.join(KINDS)}")
    if role not in ROLES:
        raise SimulationError(f"shape of {label!r}: role {role!r} is not one of {', '.join(ROLES)}")
    try:
        return ShapeSpec(
            label=label,
            kind=kind,
            role=role,
            mass=float(entry["mass"]),
            colour=tuple(float(c) for c in entry.get("colour", (0.6, 0.6, 0.6, 1.0))),
            size=tuple(float(s) for s in entry.get("size", (0.0, 0.0, 0.0))),
            radius=float(entry.get("radius", 0.0)),
            height=float(entry.get("height", 0.0)),
            wall=float(entry.get("wall", 0.01)),
            segments=int(entry.get("segments", 12)),
            handle=float(entry.get("handle", 0.0)),
            count=int(entry.get("count", 0)),
            friction=float(entry.get("friction", 0.5)),
            container=entry.get("container"),
            generic=generic,
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise SimulationError(f"shape of {label!r}: bad entry {entry!r} ({exc})") from exc


class ShapeTable:
    """Object label -> :class:`ShapeSpec`, with aliases and a generic fallback.

    >>> table = load_shape_table()
    >>> table.lookup("Cherry Tomatoes").label, table.lookup("glass").label
    ('tomato', 'drinking glass')
    """

    def __init__(self, objects: dict[str, ShapeSpec], aliases: dict[str, str], generic: ShapeSpec):
        self.objects = objects
        self.aliases = aliases
        self.generic = generic

    def find(self, label: str) -> ShapeSpec | None:
        """The entry standing for ``label``, or None when the table has none."""
        words = normalize_label(label).split(" ")
        for start in range(len(words)):
            name = " ".join(words[start:])
            for candidate in (name, name[:-1] if name.endswith("s") else None,
                              name[:-2] if name.endswith("es") else None):
                if not candidate:
                    continue
                candidate = self.aliases.get(candidate, candidate)
                if candidate in self.objects:
                    return self.objects[candidate]
        return None

    def lookup(self, label: str) -> ShapeSpec:
        """The entry for ``label``; the generic shape with an :class:`UnknownShapeWarning` if none."""
        spec = self.find(label)
        if spec is not None:
            return spec
        warnings.warn(f"no shape for {label!r} in the shape table; a generic box stands in",
                      UnknownShapeWarning, stacklevel=2)
        return self.generic


def load_shape_table(path: str | Path | None = None) -> ShapeTable:
    """Read a shape table (``shapes.json`` beside this module by default).

    Raises
    ------
    SimulationError
        When the file cannot be read or an entry is malformed.
    """
    path = Path(path) if path is not None else DEFAULT_SHAPES_PATH
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise SimulationError(f"cannot read the shape table {path}: {exc}") from exc
    objects = {normalize_label(name): _spec(normalize_label(name), entry)
               for name, entry in data.get("objects", {}).items()}
    aliases = {normalize_label(a): normalize_label(t) for a, t in data.get("aliases", {}).items()}
    for alias, target in aliases.items():
        if target not in objects:
            raise SimulationError(f"shape table alias {alias!r} names no entry ({target!r})")
    for spec in objects.values():
        if spec.is_pourable and spec.container not in objects:
            raise SimulationError(f"pourable {spec.label!r} starts in unknown container {spec.container!r}")
    generic = _spec("generic", data.get("generic", {"kind": "box", "size": [0.06] * 3, "mass": 0.15}),
                    generic=True)
    return ShapeTable(objects, aliases, generic)
