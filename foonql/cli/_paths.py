"""argparse types of the paths a command writes: checked (and a file's folder made) before any work.

Each turns a bad path into one ``error:`` line of argparse naming it, never a
traceback after the work is done.
"""

from __future__ import annotations

import argparse
from pathlib import Path

__all__ = ["STDOUT", "output_file", "output_file_or_stdout", "output_folder"]

STDOUT = "-"
"""The output path that means standard output."""


def _make_folder(folder: Path, for_path: str) -> None:
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise argparse.ArgumentTypeError(f"cannot make the folder {folder} for {for_path}: "
                                         f"{error.strerror or error}") from None


def output_file(text: str) -> Path:
    """A file to write: refused when it is a folder; its folder is made when missing."""
    path = Path(text)
    if path.is_dir():
        raise argparse.ArgumentTypeError(f"{text} is a folder; name a file to write")
    _make_folder(path.parent, text)
    return path


def output_file_or_stdout(text: str) -> Path | str:
    """:func:`output_file`, or ``-`` for standard output."""
    return STDOUT if text == STDOUT else output_file(text)


def output_folder(text: str) -> Path:
    """A folder to write into: refused when it or a folder above it is a file (the command makes it)."""
    path = Path(text)
    for folder in (path, *path.parents):
        if folder.exists():
            if not folder.is_dir():
                raise argparse.ArgumentTypeError(f"{folder} is a file; name a folder to write into")
            break
    return path

