"""Words of lesson text in a notebook: the words of its markdown cells (whitespace-separated
tokens, so a formula or a table cell counts as what a reader has to read through).

The lab's path, 00-06, holds at most 7,500 words; each notebook's share is held by
its own test.  ``python tests/notebook_words.py notebooks/0*.ipynb`` prints the counts and
their sum.
"""
from __future__ import annotations

import sys
from pathlib import Path

import nbformat


def markdown_words(notebook) -> int:
    """The words of the markdown cells of ``notebook`` (a path or a read notebook)."""
    if isinstance(notebook, (str, Path)):
        notebook = nbformat.read(notebook, as_version=4)
    return sum(len(cell.source.split()) for cell in notebook.cells
               if cell.cell_type == "markdown")


if __name__ == "__main__":
    total = 0
    for name in sys.argv[1:]:
        words = markdown_words(name)
        total += words
        print(f"{words:6d}  {name}")
    print(f"{total:6d}  in all")
