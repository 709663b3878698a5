"""Command line: ``python -m tplib doctor`` and ``python -m tplib figures --out DIR``."""
from __future__ import annotations

import argparse
import sys


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tplib", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("doctor", help="check that this machine can run the lab's shaders")
    figures = sub.add_parser("figures", help="write every figure of the lab as PNG + index.html")
    figures.add_argument("--out", default="figures", help="output folder (default: ./figures)")
    figures.add_argument("--only", default=None, help="only figures whose name contains this")
    args = parser.parse_args(argv)
    if args.command == "doctor":
        from .doctor import doctor

        return doctor()
    from .figures import write_figures
    from .gl import GLUnavailableError

    try:
        paths = write_figures(args.out, only=args.only)
    except GLUnavailableError as exc:  # what to install, without a traceback
        print(f"error: {exc}", file=sys.stderr)
        return 1
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"{len(paths)} figures written to {args.out}/ (open {args.out}/index.html)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
