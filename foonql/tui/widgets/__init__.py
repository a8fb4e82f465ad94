"""The widgets of the foonql terminal UI, one per private module."""

from foonql.tui.widgets._analysis import AnalysisPanel, BarChart, bar
from foonql.tui.widgets._annotator import Annotator, LastItemSuggester
from foonql.tui.widgets._browser import Browser
from foonql.tui.widgets._checkbox import StateCheckbox
from foonql.tui.widgets._query_editor import EXAMPLE_QUERY, QueryEditor, highlight_spans
from foonql.tui.widgets._query_pane import QueryPane
from foonql.tui.widgets._results import ResultsView, result_table
from foonql.tui.widgets._sim_log import STATUS_STYLES, SimulationLog
from foonql.tui.widgets._task_tree_view import TaskTreeView, step_producers

__all__ = [
    "EXAMPLE_QUERY",
    "STATUS_STYLES",
    "AnalysisPanel",
    "Annotator",
    "BarChart",
    "Browser",
    "LastItemSuggester",
    "QueryEditor",
    "QueryPane",
    "ResultsView",
    "SimulationLog",
    "StateCheckbox",
    "TaskTreeView",
    "bar",
    "highlight_spans",
    "result_table",
    "step_producers",
]
