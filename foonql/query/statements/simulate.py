"""``SIMULATE MAKE ... [SEED n] [FRAMES "dir"] ;``: retrieve, then run the task tree in pybullet."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from foonql.model import ObjectNode, TaskTree
from foonql.query import ast
from foonql.query.context import QueryContext, Runtime
from foonql.query.results import StatementResult
from foonql.query.statements._base import Operation, StatementKind
from foonql.query.statements.make import MakeOp, MakeResult, compile_make, run_make

if TYPE_CHECKING:  # foonql.sim loads pybullet, which only SIMULATE needs
    from foonql.sim import SimulationRun

__all__ = ["SimulateOp", "SimulateResult", "SIMULATE"]


@dataclass(frozen=True, slots=True)
class SimulateOp(Operation):
    """Retrieve, then run the task tree in the pybullet kitchen."""

    kind = "simulate"
    make: MakeOp | None = None
    seed: int = 0
    frames: Path | None = None


@dataclass(frozen=True, slots=True)
class SimulateResult(StatementResult):
    """A retrieval run in simulation: ``make`` is the retrieval, ``run`` the simulation (None if not found)."""

    kind = "simulate"
    make: MakeResult | None = None
    run: SimulationRun | None = None

    @property
    def task_tree(self) -> TaskTree | None:
        return self.make.task_tree

    @property
    def found(self) -> bool:
        return self.make.found

    @property
    def missing(self) -> tuple[ObjectNode, ...]:
        return self.make.missing

    @property
    def additions(self) -> tuple[ObjectNode, ...]:
        return self.make.additions

    def _fields(self) -> dict:
        return {**self.make._fields(), "simulation": None if self.run is None else self.run.to_dict()}

    def to_text(self) -> str:
        from foonql.sim import format_run

        text = self.make.to_text()
        return text if self.run is None else f"{text}\n{format_run(self.run)}"


def compile_simulate(node: ast.Simulate, ctx: QueryContext) -> SimulateOp:
    if node.frames is not None:
        frames = ctx.output_path(node.frames)
    elif ctx.frames_dir is not None:
        frames = ctx.frames_dir / f"line-{node.span.line}"
    else:
        frames = None
    return SimulateOp(node, compile_make(node.make, ctx), node.seed or 0, frames)


def run_simulate(op: SimulateOp, runtime: Runtime) -> SimulateResult:
    from foonql.sim import simulate_task_sequence  # pybullet loads only for SIMULATE

    made = run_make(op.make, runtime)
    if not made.found:
        return SimulateResult(op.statement, made, None)
    run = simulate_task_sequence(made.units, goal=str(made.goal), seed=op.seed, frames_dir=op.frames,
                                 progress=runtime.sim_progress)
    return SimulateResult(op.statement, made, run)


SIMULATE = StatementKind((ast.Simulate,), SimulateOp, compile_simulate, run_simulate, SimulateResult)
