"""``GENERATE MOTION "type" AT t (...), ... [LAMBDA l] [TO "file"] [PLOT "file"] ;``: a new trajectory."""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.errors import MotionError
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.statements.analysis import figure_path
from foonql.wording import counted

if TYPE_CHECKING:
    from foonql.motion import Trajectory

__all__ = ["DEFAULT_LAMBDA", "GenerateOp", "GenerateResult", "GENERATE"]

DEFAULT_LAMBDA = 1e-6
"""The regularisation lambda of the seed paper's example."""


@dataclass(frozen=True, slots=True)
class GenerateOp(Operation):
    """Generate a trajectory of the canonical motion type ``motion`` meeting ``constraints``."""

    kind = "generate"
    motion: str = ""
    constraints: Mapping[int, Mapping[str, float]] = field(default_factory=dict)
    lam: float = DEFAULT_LAMBDA
    path: Path | None = None
    plot: Path | None = None


@dataclass(frozen=True, slots=True)
class GenerateResult(StatementResult):
    """A generated trajectory (``trajectory`` holds every pose; the JSON a summary)."""

    kind = "generate"
    trajectory: Trajectory | None = field(default=None, repr=False)
    path: str | None = None
    plot: str | None = None

    def _fields(self) -> dict:
        path = self.trajectory
        return {"motion": path.motion_type, "length": len(path), "lambda": path.lam,
                "constraints": {str(t): dict(pose) for t, pose in path.constraints.items()},
                "constraint_error": path.constraint_error(),
                "start": path.pose(1), "end": path.pose(len(path)), "csv": self.path, "plot": self.plot}

    def to_text(self) -> str:
        path = self.trajectory
        pose = ", ".join(f"{name}={value:.3f}" for name, value in path.pose(len(path)).items())
        lines = [f"GENERATE MOTION {path.motion_type}: {counted(len(path), 'step')}, largest constraint error "
                 f"{path.constraint_error():.2e}", f"  end pose: {pose}"]
        lines.extend(f"  wrote {written}" for written in (self.path, self.plot) if written)
        return "\n".join(lines)


def compile_generate(node: ast.GenerateMotion, ctx: QueryContext) -> GenerateOp:
    from foonql.motion import DEGREES  # numpy and scipy come with the motion layer: imported when first asked
    from foonql.motion.generate import check_constraints

    model = ctx.motions.get(node.motion)
    if model is None:
        raise ctx.error(ctx.motions.missing_reason(node.motion), node)
    constraints: dict[int, dict[str, float]] = {}
    for constraint in node.constraints:
        if not 1 <= constraint.time <= model.length:
            raise ctx.error(f"time step {constraint.time} is outside 1..{model.length} "
                            f"(the {model.motion_type} model's length)", constraint)
        pose = constraints.setdefault(constraint.time, {})
        for value in constraint.values:
            if value.degree not in DEGREES:
                near = difflib.get_close_matches(value.degree, DEGREES, n=1)
                hint = f"; did you mean `{near[0]}`?" if near else ""
                raise ctx.error(f"unknown degree `{value.degree}`; the degrees are "
                                f"{', '.join(DEGREES)}{hint}", value)
            if value.degree in pose:
                raise ctx.error(f"`{value.degree}` is given twice at time step {constraint.time}", value)
            pose[value.degree] = value.value
    lam = DEFAULT_LAMBDA if node.regularization is None else node.regularization
    if not lam > 0:
        raise ctx.error(f"LAMBDA must be greater than 0, got {lam:g}", node)
    try:
        check_constraints(constraints, model.length)
    except MotionError as error:
        raise ctx.error(str(error), node) from None
    return GenerateOp(node, model.motion_type, constraints, lam, ctx.output_path(node.path, node),
                      figure_path(node.plot, node, ctx))


def run_generate(op: GenerateOp, runtime: Runtime) -> GenerateResult:
    from foonql.motion import generate_motion, write_csv
    from foonql.motion.plot import plot_generation

    trajectory = generate_motion(op.motion, op.constraints, op.lam, library=runtime.motions)
    path = None if op.path is None else str(write_csv(trajectory, runtime.output(op.path)))
    plot = None
    if op.plot is not None:
        plot = str(plot_generation(runtime.motions.lookup(op.motion), trajectory, runtime.output(op.plot)))
    return GenerateResult(op.statement, trajectory, path, plot)


GENERATE = StatementKind((ast.GenerateMotion,), GenerateOp, compile_generate, run_generate, GenerateResult)
