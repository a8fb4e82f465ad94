"""``normalize``: the consistency parser over files, as ``foonql normalize`` runs it.

Reads the inputs, builds the main index (after the aliases), rewrites each
file into the output folder in its own format (FOON text or JSON), and
writes ``index.tsv`` and ``records.tsv`` beside them. The sources are never
written: an output folder that is a source folder, or an output file that
is an input, is refused before anything is written.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from foonql.errors import FoonValueError
from foonql.formats import iter_foon_files, read_subgraph, write_foon, write_foon_json
from foonql.model import Subgraph
from foonql.normalize.aliases import Aliases
from foonql.normalize.index import LabelIndex, build_label_index, write_index
from foonql.normalize.records import Change, write_records
from foonql.normalize.relabel import relabel_subgraph
from foonql.progress import progress

__all__ = ["INDEX_FILE", "RECORDS_FILE", "NormalizeResult", "read_inputs", "check_outputs", "normalize_files"]

INDEX_FILE = "index.tsv"
RECORDS_FILE = "records.tsv"


@dataclass(frozen=True, slots=True)
class NormalizeResult:
    """What a run wrote: the rewritten files, the index, the changes, and the readers' warnings."""

    files: tuple[Path, ...]
    index: LabelIndex
    changes: tuple[Change, ...]
    warnings: tuple[str, ...]


def read_inputs(sources: str | os.PathLike | Iterable[str | os.PathLike], *,
                progress_bar: bool | None = None) -> list[tuple[Path, Subgraph]]:
    """Every FOON file the sources name (folders stand for their files), read, with a progress bar."""
    files = list(iter_foon_files(sources))
    if not files:
        raise FoonValueError("no FOON files (.txt or .json) found in the sources")
    return [(path, read_subgraph(path)) for path in progress(files, len(files), "reading", enabled=progress_bar)]


def check_outputs(sources: Iterable[str | os.PathLike], inputs: Iterable[Path], out_dir: Path,
                  extra: Iterable[Path] = ()) -> list[Path]:
    """The paths of the rewritten files in ``out_dir``; raise if writing would touch a source.

    Raises
    ------
    FoonValueError
        When ``out_dir`` is a source folder or the folder of an input, when
        an output path (or one of ``extra``) is an input, or when two inputs
        have the same file name.
    """
    inputs = list(inputs)
    out = out_dir.resolve()
    for source in map(Path, sources):
        if source.is_dir() and source.resolve() == out:
            raise FoonValueError(f"refusing to write into the source folder {source}: choose another -o folder")
    input_files = {path.resolve(): path for path in inputs}
    if any(path.parent == out for path in input_files):
        raise FoonValueError(f"refusing to write into {out_dir}: it holds input files; choose another -o folder")
    outputs = [out_dir / path.name for path in inputs]
    by_name: dict[str, Path] = {}
    for path in inputs:
        if by_name.setdefault(path.name, path) != path:
            raise FoonValueError(f"two inputs have the name {path.name} ({by_name[path.name]} and {path}); "
                                 "normalize them in separate runs")
    for path in (*outputs, *extra):
        if path.resolve() in input_files:
            raise FoonValueError(f"refusing to overwrite the input {input_files[path.resolve()]}")
    return outputs


def normalize_files(sources: str | os.PathLike | Iterable[str | os.PathLike], out_dir: str | os.PathLike, *,
                    aliases: Aliases | None = None, base: LabelIndex | None = None,
                    extra_outputs: Iterable[str | os.PathLike] = (),
                    progress_bar: bool | None = None) -> NormalizeResult:
    """Normalise the FOON files of ``sources`` into ``out_dir``.

    Parameters
    ----------
    sources : path or iterable of paths
        FOON files, or folders of ``.txt``/``.json`` files.
    out_dir : path
        Where the rewritten files, ``index.tsv`` and ``records.tsv`` go;
        made if missing.
    aliases : Aliases, optional
        The merges to apply (see :mod:`foonql.normalize.aliases`).
    base : LabelIndex, optional
        An earlier index whose ids are kept.
    extra_outputs : iterable of paths
        Other files the caller will write (``--propose``), checked like
        the outputs.
    progress_bar : bool, optional
        Force the progress bar on or off (default: on a terminal only).

    Raises
    ------
    FoonValueError
        When writing would overwrite a source (nothing is written then).
    FoonFormatError
        When an input cannot be read.
    """
    source_list = [sources] if isinstance(sources, (str, os.PathLike)) else list(sources)
    out_dir = Path(out_dir)
    read = read_inputs(source_list, progress_bar=progress_bar)
    outputs = check_outputs(source_list, [path for path, _ in read], out_dir,
                            [out_dir / INDEX_FILE, out_dir / RECORDS_FILE, *map(Path, extra_outputs)])
    subgraphs = [subgraph for _, subgraph in read]
    index = build_label_index(subgraphs, aliases=aliases, base=base)
    out_dir.mkdir(parents=True, exist_ok=True)
    changes: list[Change] = []
    for (path, subgraph), output in progress(list(zip(read, outputs)), len(outputs), "writing", enabled=progress_bar):
        new, found = relabel_subgraph(subgraph, index, aliases, path.name)
        (write_foon_json if path.suffix.lower() == ".json" else write_foon)(new, output)
        changes.extend(found)
    write_index(index, out_dir / INDEX_FILE)
    write_records(changes, out_dir / RECORDS_FILE)
    warnings = tuple(warning for subgraph in subgraphs for warning in subgraph.warnings)
    return NormalizeResult(tuple(outputs), index, tuple(changes), warnings)
