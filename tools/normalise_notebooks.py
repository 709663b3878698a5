"""Rewrite notebooks in the form they are committed in: the form JupyterLab saves them in.

    python tools/normalise_notebooks.py           # every notebooks/*.ipynb, in place
    python tools/normalise_notebooks.py --check   # list the ones not in that form, exit 1 if any

The form: what JupyterLab 4 with ipykernel writes on a save (nbformat 4, one-space indent,
sorted keys, the kernel's ``kernelspec`` and ``language_info``), less the two parts that depend
on the machine or the session: the Python version (``jupyter_config/jupyter_server_config.py``
drops it on every save from the README's lab command and Binder) and the outputs and execution
counts (the notebooks are committed unrun).  Cell sources, cell ids and cell metadata are left
as they are.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import nbformat

REPO = Path(__file__).resolve().parents[1]

# What ipykernel's "python3" kernel reports and JupyterLab copies into the notebook's metadata.
KERNELSPEC = {"display_name": "Python 3 (ipykernel)", "language": "python", "name": "python3"}
LANGUAGE_INFO = {
    "codemirror_mode": {"name": "ipython", "version": 3},
    "file_extension": ".py",
    "mimetype": "text/x-python",
    "name": "python",
    "nbconvert_exporter": "python",
    "pygments_lexer": "ipython3",
}


def normal_form(text: str) -> str:
    """The notebook ``text`` (an ``.ipynb`` file's contents) in its committed form."""
    nb = nbformat.reads(text, as_version=4)
    nb.metadata["kernelspec"] = dict(KERNELSPEC)
    nb.metadata["language_info"] = dict(LANGUAGE_INFO)
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = []
            cell.execution_count = None
    # nbformat.write, which the Jupyter server saves with, ends the file with a newline
    return nbformat.writes(nb) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="*", type=Path,
                        help="notebooks (default: every notebooks/*.ipynb of the repository)")
    parser.add_argument("--check", action="store_true",
                        help="change nothing; list the notebooks not in normal form, exit 1 if any")
    args = parser.parse_args(argv)
    paths = args.paths or sorted((REPO / "notebooks").glob("*.ipynb"))
    differ = []
    for path in paths:
        text = path.read_text(encoding="utf-8")
        normal = normal_form(text)
        if normal != text:
            differ.append(path)
            if not args.check:
                path.write_text(normal, encoding="utf-8")
    for path in differ:
        print(f"{'not in normal form' if args.check else 'normalised'}: {path}")
    return 1 if (args.check and differ) else 0


if __name__ == "__main__":
    sys.exit(main())
