"""The nbgitpuller link that puts the lab in each student's home (hub/README.md).

    python hub/link.py https://hub.example.edu https://git.example.edu/course/tp-shaders
    python hub/link.py HUB REPO --branch student --open notebooks/03_marching_cubes_passes.ipynb

A student who follows the link logs in, gets (or updates) the repository in ``~/tp-shaders``
and lands on the notebook.  nbgitpuller merges: a student's own edits are kept, a file they
deleted comes back.  The repository may be the lab itself or the course edition's release
(``python -m tplib release``), pushed where the hub can reach it.
"""
from __future__ import annotations

import argparse
from urllib.parse import urlencode

LAB_DIR = "tp-shaders"  # the folder hub/jupyterhub_config.py and hub/values.yaml point at
START = "notebooks/00_start_here.ipynb"


def link(hub: str, repo: str, *, branch: str = "main", target: str = LAB_DIR,
         open_path: str = START) -> str:
    """The link, for ``hub`` (its public URL) and ``repo`` (a git URL the hub can clone)."""
    if not hub.startswith(("http://", "https://")) or not repo:
        raise ValueError(f"hub must be the hub's URL (https://…) and repo a git URL; got "
                         f"hub={hub!r}, repo={repo!r}")
    query = urlencode({"repo": repo, "branch": branch, "targetpath": target,
                       "urlpath": f"lab/tree/{target}/{open_path}"})
    return f"{hub.rstrip('/')}/hub/user-redirect/git-pull?{query}"


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("hub", help="the hub's public URL")
    parser.add_argument("repo", help="the lab's git repository (or the course release's)")
    parser.add_argument("--branch", default="main")
    parser.add_argument("--open", default=START, dest="open_path",
                        help=f"the notebook it opens, inside the lab (default {START})")
    args = parser.parse_args(argv)
    print(link(args.hub, args.repo, branch=args.branch, open_path=args.open_path))


if __name__ == "__main__":
    main()
