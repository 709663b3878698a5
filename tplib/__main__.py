"""Command line: ``python -m tplib doctor``, ``python -m tplib figures --out DIR``, and the
teacher's ``python -m tplib release DIR``, ``python -m tplib key --out DIR`` (the answer
document), ``python -m tplib key --question qNN --student NAME`` (a hand-out; ``key`` runs
only where the teacher's key is: the checkout's teacher/, or ``pip install ./teacher``) and
``python -m tplib class-report COURSE [--json FILE]``."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m tplib", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    sub.add_parser("doctor", help="check that this machine can run the lab's shaders")
    figures = sub.add_parser("figures", help="write every figure of the lab as PNG + index.html")
    figures.add_argument("--out", default="figures", help="output folder (default: ./figures)")
    figures.add_argument("--only", default=None, help="only figures whose name contains this")
    _add_teacher_commands(sub)
    args = parser.parse_args(argv)
    if args.command in ("release", "key", "class-report"):
        return _run_teacher_command(args)
    if args.command == "doctor":
        from tplib.doctor import doctor

        return doctor()
    from tplib.lessons.figure_book import write_figures
    from tplib.gl import GLUnavailableError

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


# ---- the teacher's commands (tplib.course; the teacher extra: nbgrader)
def _add_teacher_commands(sub) -> None:
    release = sub.add_parser("release", help="make DIR an nbgrader course of the lab "
                                             "(teacher extra)")
    release.add_argument("dir", help="the course directory (new or empty)")
    release.add_argument("--lang", default="en",
                         help="the notebooks' language: en, or fr (the French edition)")
    release.add_argument("--force", action="store_true",
                         help="rewrite the release's files in a non-empty DIR (the gradebook "
                              "and the students' folders stay)")
    release.add_argument("--notebooks", default=None,
                         help="the lab's notebooks folder (default: the checkout's notebooks/)")
    release.add_argument("--only", nargs="+", default=None, metavar="NN",
                         help="release only the notebooks whose names start with these "
                              "(a short course; the check that Q1-Q12 are all there is skipped)")
    release.add_argument("--cell-timeout", type=float, default=None,
                         help="seconds a cell may run in nbgrader autograde (default 600)")
    release.add_argument("--question-timeout", type=float, default=None,
                         help="seconds the grading of one question may take (default 120)")
    key = sub.add_parser("key", help="write the teacher's answer document, or one question's "
                                     "hand-out (needs the key: the checkout's teacher/)")
    key.add_argument("--out", default=None, help="output folder (the answer document: "
                                                 "required; a hand-out: default .)")
    key.add_argument("--question", default=None,
                     help="hand out this question's lines (q01 ... q12) to --student")
    key.add_argument("--student", default=None, help="the student's id, for --question")
    key.add_argument("--lang", default="en", help="the answer document's language: en, or fr")
    key.add_argument("--course", default=".",
                     help="the course folder whose handouts.json records a hand-out "
                          "(default: .); that question earns 0")
    report = sub.add_parser("class-report", help="after nbgrader autograde: what the class got "
                                                 "wrong, COURSE/class_report.html (teacher extra)")
    report.add_argument("course", help="the course directory")
    report.add_argument("--json", default=None, help="also write the numbers to this file")
    report.add_argument("--lang", default=None, help="the page's language (default: the "
                                                     "environment's)")


def _run_key_command(args) -> int:
    from tplib.student import key as _key

    if not _key.available():
        print("error: the teacher's key is not on this machine (tplib's wheel holds no answer); "
              "run this in the course's checkout, which has teacher/key/, or install the key "
              "there with: pip install ./teacher", file=sys.stderr)
        return 2
    if args.question is None and args.student is None:
        if args.out is None:
            print("error: --out DIR is required for the answer document (or give --question "
                  "and --student for a hand-out)", file=sys.stderr)
            return 2
        return None  # the answer document: _run_teacher_command goes on
    if args.question is None or args.student is None:
        print("error: a hand-out needs both --question qNN and --student NAME", file=sys.stderr)
        return 2
    from tplib.course.handouts import LEDGER, write_handout

    try:
        path = write_handout(args.question, args.student, args.out or ".", args.course)
    except (ValueError, OSError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    print(f"the hand-out: {path} (give it to {args.student}: answers.use_handout(\"{path.name}\") "
          f"in their notebook); recorded in {Path(args.course) / LEDGER}: "
          f"{args.question} earns 0 for {args.student}")
    return 0


def _run_teacher_command(args) -> int:
    if args.command == "key":
        done = _run_key_command(args)
        if done is not None:
            return done
    try:
        from tplib import course

        if args.command == "release":
            limits = {name: value for name, value in (
                ("cell_timeout", args.cell_timeout), ("question_timeout", args.question_timeout))
                if value is not None}
            written = course.release(args.dir, lang=args.lang, force=args.force,
                                     notebooks=args.notebooks, only=args.only, **limits)
            print(f"{len(written)} notebooks written to {args.dir}/source/tp_shaders/; next, in "
                  f"{args.dir}: nbgrader generate_assignment tp_shaders (see its README.md)")
            return 0
        if args.command == "class-report":
            from tplib.course.class_report import write_report
            from tplib.i18n import set_language

            set_language(args.lang)
            written = write_report(args.course, args.json)
            print(f"the class report: {', '.join(str(p) for p in written)}")
            return 0
        paths = course.write_answer_document(args.out, lang=args.lang)
    except ImportError as exc:  # nbformat, mistune: the teacher's extra
        print(f"error: {exc}; install the teacher's tools: pip install \"tplib[teacher]\"",
              file=sys.stderr)
        return 1
    except (ValueError, FileExistsError, FileNotFoundError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    from tplib.course.answer_key import missing

    if missing():
        print(f"warning: the key has no answer for {', '.join(missing())} "
              "(teacher/key/qNN.glsl, .py or .json)", file=sys.stderr)
    print(f"the answer document: {', '.join(str(p) for p in paths)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
