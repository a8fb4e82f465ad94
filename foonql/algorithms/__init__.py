"""Pure algorithms over the domain model: task-tree retrieval, expansion, retrieval with substitutes,
FOON-GEN's compressed retrieval."""

from foonql.algorithms._compress import CompressedNetwork, compress_network, generalise_node
from foonql.algorithms._index import CostSpec, RetrievalIndex, build_index, default_kitchen
from foonql.algorithms.expansion import SimilarLabels, expand_units
from foonql.algorithms.generalise import GeneralisedRetriever, GeneralisedTree, StoodFor
from foonql.algorithms.retrieval import STRATEGIES, TaskTreeRetriever, retrieve_task_tree
from foonql.algorithms.substitutes import SubstitutedTree, kitchen_substitutes, retrieve_with_substitutes, tree_leaves

__all__ = [
    "STRATEGIES",
    "CompressedNetwork",
    "CostSpec",
    "GeneralisedRetriever",
    "GeneralisedTree",
    "RetrievalIndex",
    "SimilarLabels",
    "SubstitutedTree",
    "TaskTreeRetriever",
    "StoodFor",
    "build_index",
    "compress_network",
    "default_kitchen",
    "expand_units",
    "generalise_node",
    "kitchen_substitutes",
    "retrieve_task_tree",
    "retrieve_with_substitutes",
    "tree_leaves",
]
