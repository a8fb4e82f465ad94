"""The Simulate tab: a SIMULATE statement, a progress bar and the step log as the steps run."""

from __future__ import annotations

from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import Horizontal, Vertical
from textual.message import Message
from textual.widgets import Button, Input, ProgressBar, RichLog, Static

from foonql import SimulateResult, StepResult, format_run

__all__ = ["SimulationLog", "STATUS_STYLES"]

STATUS_STYLES = {"done": "bold green", "failed": "bold red", "not simulated": "yellow"}
"""How each step status of :class:`foonql.sim.StepResult` is shown."""

EXAMPLE = 'SIMULATE MAKE "water" (in ["drinking glass"]) GIVEN kitchen SEED 0 ;'


class SimulationLog(Vertical):
    """Run a ``SIMULATE MAKE ...`` statement and follow it step by step.

    ``enter`` in the statement box, the button, ``ctrl+r`` or ``f5`` post
    :class:`SimulationLog.Requested`; the app runs it in a worker and calls
    :meth:`begin`, :meth:`step` for each step as it ends, then :meth:`finish` (or :meth:`fail`).
    """

    BINDINGS = [Binding("ctrl+r,f5", "run", "Simulate")]

    class Requested(Message):
        """``log`` asks to run the SIMULATE statement ``text``."""

        def __init__(self, log: SimulationLog, text: str) -> None:
            super().__init__()
            self.log = log
            self.text = text

        @property
        def control(self) -> SimulationLog:
            return self.log

    def compose(self) -> ComposeResult:
        with Horizontal(classes="form-row"):
            yield Input(EXAMPLE, id="sim-statement")
            yield Button("Simulate ^r", id="sim-run", variant="primary")
        yield ProgressBar(id="sim-progress", show_eta=False)
        yield RichLog(id="sim-log", wrap=True, markup=False)
        yield Static("", id="sim-summary")

    def action_run(self) -> None:
        self.post_message(self.Requested(self, self.query_one("#sim-statement", Input).value))

    def on_input_submitted(self, event: Input.Submitted) -> None:
        event.stop()
        self.action_run()

    def on_button_pressed(self, event: Button.Pressed) -> None:
        event.stop()
        self.action_run()

    def set_statement(self, text: str) -> None:
        """Put ``text`` in the statement box (the Query tab hands over a MAKE this way)."""
        self.query_one("#sim-statement", Input).value = text

    def begin(self, text: str) -> None:
        """A run of ``text`` starts: clear the log, the bar waits for the first step."""
        self.query_one("#sim-log", RichLog).clear().write(Text(f"running {text}", style="bold"))
        self.query_one("#sim-progress", ProgressBar).update(total=None, progress=0)
        self.query_one("#sim-summary", Static).update("")

    def step(self, number: int, total: int, result: StepResult) -> None:
        """Step ``number`` of ``total`` ended as ``result`` says."""
        line = Text(f"[{number}/{total}] {result.motion} {', '.join(result.objects)}: ")
        line.append(result.status, style=STATUS_STYLES.get(result.status, ""))
        figures = ", ".join(f"{key}={value}" for key, value in result.measurements.items())
        detail = result.reason if result.status == "not simulated" else figures
        if detail:
            line.append(f"  {detail}", style="dim")
        self.query_one("#sim-log", RichLog).write(line)
        self.query_one("#sim-progress", ProgressBar).update(total=total, progress=number)

    def finish(self, result: SimulateResult) -> None:
        """A SIMULATE ended: the shape table's warnings and the totals, or why nothing was simulated."""
        run = result.run
        if run is None:
            self.fail(result.make.to_text().splitlines()[0])
            return
        summary = format_run(run).splitlines()[-1]
        log = self.query_one("#sim-log", RichLog)
        for note in run.warnings:
            log.write(Text(note, style="yellow"))
        log.write(Text(summary, style="bold"))
        self.query_one("#sim-summary", Static).update(Text(summary, style="bold"))

    def fail(self, message: str) -> None:
        """The run stopped, or found nothing to simulate: say why."""
        self.query_one("#sim-log", RichLog).write(Text(message, style="bold red"))
        self.query_one("#sim-summary", Static).update(Text(message, style="bold red"))
        self.query_one("#sim-progress", ProgressBar).update(total=1, progress=0)
