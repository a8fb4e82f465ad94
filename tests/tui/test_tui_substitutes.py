"""The Query tab shows the substitutions of ALLOW SUBSTITUTES and the derived steps of WITH EXPANSION."""

from __future__ import annotations

import pytest
from tests.tui.tui_support import SIZE, run_query, settle
from textual.widgets import OptionList, Static, Tree

from foonql import default_kb
from foonql.normalize import Similarity, open_wordnet
from foonql.tui import FoonqlApp
from foonql.tui.widgets import TaskTreeView

pytestmark = pytest.mark.skipif(not Similarity(open_wordnet()).available, reason="WordNet is not installed")


def _walk(node):
    yield node
    for child in node.children:
        yield from _walk(child)


async def test_a_make_with_substitutes_shows_each_substitution_and_where_it_stands(tmp_path):
    app = FoonqlApp(default_kb(), base_dir=tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'KITCHEN k = kitchen - { "cup" } ;\nMAKE "tea" GIVEN k ALLOW SUBSTITUTES ;')
        tree = app.query_one(TaskTreeView).query_one(Tree)
        branch = tree.root.children[0]
        assert str(branch.label) == "substitutions (1)"
        assert [str(leaf.label) for leaf in branch.children] == ['"drinking glass" (empty) for "cup" (empty)  (wup 0.88)']
        labels = [str(node.label) for node in _walk(tree.root)]
        assert "cup (empty)  (kitchen: drinking glass (empty) stands for it, wup 0.88)" in labels
        assert "found, 12 steps" in str(app.query_one("#result-summary", Static).render())


async def test_a_make_with_expansion_marks_its_derived_steps(tmp_path):
    kb = default_kb()
    app = FoonqlApp(kb, base_dir=tmp_path)
    async with app.run_test(size=SIZE) as pilot:
        await settle(app, pilot)
        await run_query(app, pilot, 'EXPAND ABOVE 0.85 ;\nKITCHEN k = kitchen - { "spoon" } ;\n'
                                    'MAKE "hot chocolate" GIVEN k WITH EXPANSION ;')
        steps = app.query_one("#task-steps", OptionList)
        prompts = [str(steps.get_option_at_index(index).prompt) for index in range(steps.option_count)]
        derived = [prompt for prompt in prompts if prompt.endswith("[derived: spoon -> fork (wup 0.90)]")]
        assert derived and len(derived) < len(prompts) and "with fork" in derived[0]
