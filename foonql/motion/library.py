"""The motion library: every fitted model under ``motions/``, looked up by FOON motion type.

``motions/<type>/`` holds ``demonstrations.npz`` and ``demonstrations.json``
(the seeded demonstrations and how they were made) and ``model.npz`` and
``model.json`` (the fitted model). A FOON motion label finds its model by the
model's name or one of its aliases (``slice`` finds ``chop``), compared as
:func:`foonql.model.normalize_label` compares labels.

:func:`regenerate_motion` remakes one type's demonstrations and model from
the seeded generator, bit for bit; :func:`refit_motion` refits a model from
the stored demonstrations.
"""

from __future__ import annotations

import os
import zlib
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

from foonql.data import MOTIONS, data_path
from foonql.errors import MotionError
from foonql.model import normalize_label
from foonql.motion.demonstrations import (
    ANGLE_NOISE,
    MOTION_SPECS,
    POSITION_NOISE,
    SAMPLE_RATE,
    SEED,
    generate_demonstrations,
)
from foonql.motion.model import MotionModel, fit_motion_model, load_model, save_model
from foonql.motion.storage import load_demonstrations, read_json, save_demonstrations, write_json

__all__ = [
    "MOTIONS_ENV",
    "LIBRARY_FIT",
    "FRAME",
    "MotionLibrary",
    "motions_dir",
    "load_library",
    "default_library",
    "regenerate_motion",
    "refit_motion",
]

MOTIONS_ENV = "FOONQL_MOTIONS"
"""Environment variable naming another motion library folder."""

LIBRARY_FIT = {"length": 500, "variance": 0.95, "n_harmonics": None, "n_basis": 100, "ridge": 1e-6,
               "window": 100}
"""The fit settings of the library's models: T = 500 steps, M for 95% of each degree's
variance, smoothing on 100 cubic B-splines, a DTW band of 100 steps (the generator's timing
warps shift a sample by at most 75 steps)."""

FRAME = ("table frame: origin on the table top, x away from the robot along the table, "
         "y to its left, z up; metres. Angles: roll phi, pitch theta, yaw psi of the held "
         "object or tool, zero upright; radians.")
"""The spatial frame of the demonstrations, written to their metadata."""


def motions_dir() -> Path:
    """The library folder: ``$FOONQL_MOTIONS``, else the packaged ``motions/``."""
    configured = os.environ.get(MOTIONS_ENV)
    return Path(configured) if configured else data_path(MOTIONS)


@dataclass(frozen=True)
class MotionLibrary:
    """Motion models by canonical type, with an index of their names and aliases.

    >>> library = default_library()
    >>> library.lookup("Slice").motion_type, library.get("crack") is None
    ('chop', True)
    """

    models: Mapping[str, MotionModel]
    directory: Path | None = None
    _index: dict[str, str] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        index: dict[str, str] = {}
        for name, model in self.models.items():
            for label in (name, *model.aliases):
                key = normalize_label(label)
                if index.get(key, name) != name:
                    raise MotionError(f"The label {label!r} names both {index[key]!r} and {name!r}.")
                index[key] = name
        object.__setattr__(self, "_index", index)

    @property
    def types(self) -> tuple[str, ...]:
        """The canonical motion types, sorted."""
        return tuple(sorted(self.models))

    def resolve(self, motion_type: str) -> str | None:
        """The canonical type serving the FOON motion label ``motion_type``, or None."""
        return self._index.get(normalize_label(motion_type))

    def get(self, motion_type: str) -> MotionModel | None:
        """The model serving ``motion_type``, or None when there is none."""
        name = self.resolve(motion_type)
        return None if name is None else self.models[name]

    def missing_reason(self, motion_type: str) -> str:
        """Why ``motion_type`` has no model, as a sentence naming the known types."""
        return (f"No motion model for {motion_type!r}; the library has "
                f"{', '.join(self.types) or 'no models'} (and their aliases).")

    def lookup(self, motion_type: str) -> MotionModel:
        """The model serving ``motion_type``; MotionError when there is none."""
        model = self.get(motion_type)
        if model is None:
            raise MotionError(self.missing_reason(motion_type))
        return model

    def __contains__(self, motion_type: object) -> bool:
        return isinstance(motion_type, str) and self.resolve(motion_type) is not None

    def __iter__(self) -> Iterator[MotionModel]:
        return (self.models[name] for name in self.types)

    def __len__(self) -> int:
        return len(self.models)


def load_library(directory: str | Path | None = None) -> MotionLibrary:
    """Load every model under ``directory`` (default :func:`motions_dir`).

    Each sub-folder with a ``model.json`` is one model; a folder without
    models gives an empty library.
    """
    directory = motions_dir() if directory is None else Path(directory)
    if not directory.is_dir():
        raise MotionError(f"{directory}: no such motion library folder.")
    models = {}
    for meta in sorted(directory.glob("*/model.json")):
        model = load_model(meta.parent)
        models[model.motion_type] = model
    return MotionLibrary(models, directory)


@lru_cache(maxsize=1)
def default_library() -> MotionLibrary:
    """The library in :func:`motions_dir`, loaded once."""
    return load_library()


def _demonstration_metadata(motion_type: str, lengths: list[int]) -> dict:
    spec = MOTION_SPECS[motion_type]
    return {
        "motion_type": motion_type,
        "aliases": list(spec.aliases),
        "description": spec.description,
        "generator": "foonql.motion.demonstrations",
        "seed": [SEED, zlib.crc32(motion_type.encode("utf-8"))],
        "n_trials": len(lengths),
        "lengths": lengths,
        "sample_rate_hz": SAMPLE_RATE,
        "noise": {"position_m": POSITION_NOISE, "angle_rad": ANGLE_NOISE},
        "frame": FRAME,
    }


def regenerate_motion(motion_type: str, directory: str | Path | None = None) -> MotionModel:
    """Remake the seeded demonstrations of ``motion_type`` and fit its model, writing both.

    The same code gives the same bytes: ``git status`` stays clean after a
    regeneration of an unchanged library.
    """
    directory = (motions_dir() if directory is None else Path(directory)) / motion_type
    directory.mkdir(parents=True, exist_ok=True)
    trials = generate_demonstrations(motion_type)
    save_demonstrations(directory / "demonstrations.npz", trials)
    write_json(directory / "demonstrations.json",
               _demonstration_metadata(motion_type, [len(trial) for trial in trials]))
    return refit_motion(motion_type, directory.parent)


def refit_motion(motion_type: str, directory: str | Path | None = None, **settings) -> MotionModel:
    """Fit the model of ``motion_type`` from its stored demonstrations and save it.

    ``settings`` override :data:`LIBRARY_FIT` (``length``, ``variance``,
    ``n_harmonics``, ``n_basis``, ``ridge``, ``window``).
    """
    unknown = set(settings) - set(LIBRARY_FIT)
    if unknown:
        raise MotionError(f"Unknown fit settings: {', '.join(sorted(unknown))}.")
    folder = (motions_dir() if directory is None else Path(directory)) / motion_type
    if not (folder / "demonstrations.npz").is_file():
        raise MotionError(f"{folder}: no demonstrations of {motion_type!r} to fit.")
    meta = read_json(folder / "demonstrations.json")
    source = {key: meta[key] for key in ("generator", "seed", "sample_rate_hz", "frame") if key in meta}
    model = fit_motion_model(
        load_demonstrations(folder / "demonstrations.npz"),
        motion_type,
        aliases=meta.get("aliases", ()),
        source=source,
        **{**LIBRARY_FIT, **settings},
    )
    save_model(model, folder)
    return model
