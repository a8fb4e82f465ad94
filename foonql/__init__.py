"""foonql: a FOON knowledge base with a query language, task-tree retrieval, motions and simulation.

The front door, for scripts (the CLI and the TUI call the same functions)::

    import foonql
    kb = foonql.open_kb()                      # in memory; a folder or http://host:port persists
    foonql.load(kb, ["recipes/"])              # FOON text/JSON files or RDF exports, all or nothing
    session = foonql.Session(kb)
    result, = session.run('MAKE "sandwich" GIVEN kitchen ;')
    tree = result.task_tree                    # the task sequence, in execution order
    path = foonql.generate_motion("pour", {1: {"x": 1.0, "y": 0.5}, 490: {"x": 0.3, "y": 0.3}})
    run = foonql.simulate_task_sequence(tree.units)

Names are imported on first use, so ``import foonql`` stays cheap.

References
----------
D. Paulius, Y. Huang, R. Milton, W. D. Buchanan, J. Sam, Y. Sun, "Functional
Object-Oriented Network for Manipulation Learning", IROS 2016.
"""

from __future__ import annotations

from foonql.lazy import lazy_exports

# Where each public name lives; grouped by layer, along the data flow. The CLI and the TUI
# import only these names (tests/test_layers.py checks it).
_LAYERS = {
    "foonql.model": ("ObjectNode", "State", "MotionNode", "ObjectRef", "FunctionalUnit", "FoonNetwork",
                     "Subgraph", "TaskTree", "normalize_label", "DerivedUnit", "ItemSubstitution", "Substitution"),
    "foonql.formats": ("read_foon", "write_foon", "generate_foon", "validate_foon", "check_foon",
                       "iter_foon_files", "read_subgraph", "read_kitchen", "read_cost_table", "read_text"),
    "foonql.formats.pddl": ("pddl_for_goal", "write_pddl"),
    "foonql.rdf": ("KnowledgeBase", "MergeReport"),
    "foonql.rdf.validate": ("validate_kb",),
    "foonql.kb": ("open_kb", "open_dataset", "default_kb", "load", "stats", "export", "export_text", "dataset_dir",
                  "write_dataset_dump"),
    "foonql.normalize": ("build_label_index", "read_aliases", "read_inputs", "read_index", "normalize_files",
                         "find_duplicates", "generate_proposals", "open_wordnet", "LabelIndex",
                         "DuplicateReport", "INDEX_FILE", "RECORDS_FILE", "Similarity", "read_senses", "packaged_senses",
                         "similarity", "chosen_synset"),
    "foonql.normalize.categories": ("Categories", "categories_for", "read_categories", "write_categories"),
    "foonql.algorithms": ("build_index", "default_kitchen", "RetrievalIndex", "retrieve_task_tree",
                          "compress_network", "GeneralisedRetriever", "GeneralisedTree"),
    "foonql.analysis": ("centrality", "frequency", "composite_counts", "projection", "sparse_projection",
                        "projection_summary", "write_projection",
                        "plot_centrality", "plot_frequency", "draw_units", "select_units", "CentralityRow"),
    "foonql.motion": ("generate_motion", "plan_trajectories", "load_library", "motions_dir", "DEGREES",
                      "MOTION_SPECS", "MotionModel"),
    "foonql.motion.generate": ("generate_trajectory",),
    "foonql.motion.library": ("refit_motion", "regenerate_motion"),
    "foonql.motion.trajectory": ("format_csv", "write_csv"),
    "foonql.motion.plot": ("plot_generation",),
    "foonql.sim": ("StepResult", "format_run", "write_report"),
    "foonql.sim.simulate": ("simulate_task_sequence",),
    "foonql.query": ("Session", "parse_query", "parse_object", "parse_states", "quote_string", "render_object",
                     "tokenize", "is_keyword", "step_command", "StatementResult", "MakeResult", "SimulateResult",
                     "StatsResult"),
    "foonql.query.resolve": ("Vocabulary",),
    "foonql.query.statements.expand": ("expand_kb",),
}
__getattr__, __dir__, __all__ = lazy_exports(__name__, _LAYERS)
