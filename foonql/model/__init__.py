"""The FOON domain model: pure Python, no I/O, no rdflib."""

from foonql.model.derivation import DerivedUnit, ItemSubstitution, Substitution, relabel_node, relabel_unit, unit_labels
from foonql.model.network import FoonNetwork, SourceFile, Subgraph
from foonql.model.nodes import LEVELS, MotionNode, ObjectNode, State, check_level, normalize_label
from foonql.model.unit import FunctionalUnit, ObjectRef
from foonql.model.task_tree import TaskStep, TaskTree, validate_task_tree

__all__ = [
    "LEVELS",
    "DerivedUnit",
    "ItemSubstitution",
    "Substitution",
    "FoonNetwork",
    "FunctionalUnit",
    "MotionNode",
    "ObjectNode",
    "ObjectRef",
    "SourceFile",
    "State",
    "Subgraph",
    "TaskStep",
    "TaskTree",
    "check_level",
    "normalize_label",
    "relabel_node",
    "relabel_unit",
    "unit_labels",
    "validate_task_tree",
]
