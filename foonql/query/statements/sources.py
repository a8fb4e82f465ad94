"""``SHOW SOURCES OF MAKE ... ;``: where each step of a task tree comes from.

For each step of the tree ``MAKE ...`` retrieves (with every clause ``MAKE``
takes), the source files the unit was annotated in and the videos those
files name (their ``# Source:`` lines); for a derived unit (``WITH
EXPANSION``), the annotated unit it was derived from, the substitution, and
that unit's files and videos; for a step found by generalisation (``WITH
GENERALISATION``) with other objects than the annotated unit it was mapped
from, that unit and its files. When no tree exists, the result is the
``MAKE``'s own, saying what blocks the goal.
"""

from __future__ import annotations

from dataclasses import dataclass

from foonql.model import FunctionalUnit
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.render import step_command, unit_json
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.statements.make import MakeOp, MakeResult, compile_make, derivation_json, run_make
from foonql.wording import counted

__all__ = ["SourcesOp", "SourcesResult", "StepSources", "SHOW_SOURCES"]


@dataclass(frozen=True, slots=True)
class SourcesOp(Operation):
    kind = "sources"
    make: MakeOp | None = None


@dataclass(frozen=True, slots=True)
class StepSources:
    """Where one step comes from: its files with their videos (of the original unit, for a derived step)."""

    number: int
    unit: FunctionalUnit
    files: tuple[tuple[str, tuple[str, ...]], ...]
    mapped_from: FunctionalUnit | None = None
    """With ``WITH GENERALISATION``: the annotated unit a step with other objects was mapped from."""


@dataclass(frozen=True, slots=True)
class SourcesResult(StatementResult):
    """The retrieval and, when a tree was found, the sources of each of its steps."""

    kind = "sources"
    make: MakeResult | None = None
    steps: tuple[StepSources, ...] = ()

    def _fields(self) -> dict:
        make = self.make
        steps = []
        for step in self.steps:
            derived = make.derivation(step.unit)
            steps.append({"step": step.number, "unit": unit_json(step.unit),
                          "sources": [{"file": name, "videos": list(videos)} for name, videos in step.files],
                          "derived": None if derived is None else derivation_json(derived),
                          "generalised_from": None if step.mapped_from is None else unit_json(step.mapped_from)})
        return {"make": make._fields(), "found": make.found, "steps": steps}

    def to_text(self) -> str:
        make = self.make
        if not make.found:
            return make.to_text()
        head = make.to_text().splitlines()[0].replace("MAKE ", "SHOW SOURCES OF MAKE ", 1)
        lines = [head]
        for step in self.steps:
            lines.append(f"  {step.number}. {step_command(step.unit, make.level)}")
            derived = make.derivation(step.unit)
            if derived is not None:
                lines.append(f"     derived by {derived.substitution} from: "
                             f"{step_command(derived.original, make.level)}")
            if step.mapped_from is not None:
                lines.append(f"     generalised from: {step_command(step.mapped_from, make.level)}")
            for name, videos in step.files:
                lines.append(f"     annotated in {name}" + (f" (video {', '.join(videos)})" if videos else ""))
            if not step.files:
                lines.append("     annotated in no known file")
        lines.extend(line for line in make.to_text().splitlines()[1:] if line.startswith("  ") and
                     not line.lstrip()[:1].isdigit())
        return "\n".join(lines)


def compile_sources(node: ast.ShowSources, ctx: QueryContext) -> SourcesOp:
    return SourcesOp(node, compile_make(node.make, ctx))


def run_sources(op: SourcesOp, runtime: Runtime) -> SourcesResult:
    make = run_make(op.make, runtime)
    files = runtime.views.source_files()
    steps = []
    for number, unit in enumerate(make.units, 1):
        derived = make.derivation(unit)
        mapped = None if make.generalisation is None else make.generalisation.mapped_from(unit)
        annotated = mapped or (unit if derived is None else derived.original)
        steps.append(StepSources(number, unit, tuple((name, files.get(name, (None, ()))[1])
                                                    for name in sorted(annotated.sources)), mapped))
    return SourcesResult(op.statement, make, tuple(steps))


SHOW_SOURCES = StatementKind((ast.ShowSources,), SourcesOp, compile_sources, run_sources, SourcesResult)
