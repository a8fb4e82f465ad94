"""A checkbox that shows whether it is checked, compact or not: ``[x]`` or ``[ ]``."""

from __future__ import annotations

from textual.widgets import Checkbox

__all__ = ["StateCheckbox"]


class StateCheckbox(Checkbox):
    """A :class:`~textual.widgets.Checkbox` whose mark is ``x`` when checked and blank when not.

    Textual's compact checkbox draws its mark as ``X`` whatever its value (only
    the colours differ, and compact drops them), so the state is in the mark.
    """

    BUTTON_LEFT = "["
    BUTTON_RIGHT = "]"
    BUTTON_INNER = " "

    def watch_value(self) -> None:
        self.BUTTON_INNER = "x" if self.value else " "
        super().watch_value()
