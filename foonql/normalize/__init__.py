"""Label consistency: the main index, relabelled subgraphs, the records file, WordNet duplicates.

The consistency parser of the FOON paper (section "Merging Subgraphs"):
:func:`build_label_index` gives every object, state and motion label one id,
:func:`relabel_subgraph` rewrites subgraphs with those ids and the labels
of the user's alias file, and the records file lists every change.
:func:`find_duplicates` proposes aliases (plurals, stems, WordNet synonyms,
Wu-Palmer similarity) for the user to review; :class:`Similarity` scores two
object labels over one chosen WordNet sense each (docs/expansion.md). docs/normalize.md has the
file formats and the rules.
"""

from foonql.normalize.aliases import Aliases, alias_line, parse_aliases, read_aliases
from foonql.normalize.categories import (
    Categories,
    categories_for,
    category_line,
    derive_categories,
    generate_categories,
    network_categories,
    parse_categories,
    read_categories,
    write_categories,
)
from foonql.normalize.duplicates import (
    SENSE_LEXNAMES,
    DuplicateReport,
    Evidence,
    Proposal,
    find_duplicates,
    generate_proposals,
    label_stems,
    wu_palmer,
)
from foonql.normalize.index import (
    INDEX_HEADER,
    KINDS,
    MOTION,
    OBJECT,
    STATE,
    LabelIndex,
    Occurrence,
    build_label_index,
    generate_index,
    iter_labels,
    parse_index,
    read_index,
    write_index,
)
from foonql.normalize.pipeline import INDEX_FILE, RECORDS_FILE, NormalizeResult, normalize_files, read_inputs
from foonql.normalize.records import (
    CHANGE_KINDS,
    RECORD_HEADER,
    Change,
    generate_records,
    parse_records,
    read_records,
    write_records,
)
from foonql.normalize.relabel import relabel_subgraph, relabel_unit
from foonql.normalize.similarity import (
    MEASURES,
    ChosenSense,
    SenseFile,
    Similarity,
    chosen_synset,
    default_similarity,
    packaged_senses,
    parse_senses,
    path_similarity,
    read_senses,
    sense_line,
    similarity,
)
from foonql.normalize.wordnet import LEXNAMES, WordNet, build_wordnet_corpus, cache_dir, open_wordnet

__all__ = [
    "Aliases", "alias_line", "parse_aliases", "read_aliases",
    "Categories", "categories_for", "category_line", "derive_categories", "generate_categories",
    "network_categories", "parse_categories", "read_categories", "write_categories",
    "SENSE_LEXNAMES", "DuplicateReport", "Evidence", "Proposal", "find_duplicates", "generate_proposals", "label_stems", "wu_palmer",
    "INDEX_HEADER", "KINDS", "MOTION", "OBJECT", "STATE", "LabelIndex", "Occurrence", "build_label_index",
    "generate_index", "iter_labels", "parse_index", "read_index", "write_index",
    "INDEX_FILE", "RECORDS_FILE", "NormalizeResult", "normalize_files", "read_inputs",
    "CHANGE_KINDS", "RECORD_HEADER", "Change", "generate_records", "parse_records", "read_records",
    "write_records",
    "relabel_subgraph", "relabel_unit",
    "MEASURES", "ChosenSense", "SenseFile", "Similarity", "chosen_synset", "default_similarity", "packaged_senses", "parse_senses",
    "path_similarity", "read_senses", "sense_line", "similarity",
    "LEXNAMES", "WordNet", "build_wordnet_corpus", "cache_dir", "open_wordnet",
]
