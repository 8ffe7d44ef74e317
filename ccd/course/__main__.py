"""The course's command line: ``python -m ccd build``, ``handout DEST`` and ``teacher-kit DEST``.

Every error is one line on stderr: exit status 2 for a command the tooling cannot carry
out as asked (bad option, bad folder), 1 for ``build --check`` finding stale notebooks.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .handout import write_handout
from .kit import write_kit
from .layout import ENGLISH, LANGUAGES, CourseError

PROG = "python -m ccd"
USAGE_ERROR = 2


class _Parser(argparse.ArgumentParser):
    """argparse, with its errors on one line (no usage block) and exit status 2."""

    def error(self, message: str):
        self.exit(USAGE_ERROR, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def main(argv: list[str] | None = None) -> int:
    """Run the command line `argv` (default: ``sys.argv[1:]``); return the exit status."""
    try:
        args = _parser().parse_args(argv)
    except SystemExit as stop:  # argparse's --help (0) or its one-line usage error (2)
        return stop.code
    try:
        return args.run(args)
    except CourseError as error:
        print(f"{PROG} {args.command}: error: {error}", file=sys.stderr)
        return USAGE_ERROR


def _build(args: argparse.Namespace) -> int:
    try:
        from .build import build  # here, not above: only building needs nbgrader
    except ModuleNotFoundError as missing:
        raise CourseError(f"building needs {missing.name.split('.')[0]} (the teacher extra): "
                          "python -m pip install -e '.[teacher]'") from None
    report = build(args.root, check=args.check, execute=not args.no_execute, only=args.only)
    for path in report.written:
        print(f"wrote {path}")
    for problem in report.stale:
        print(problem, file=sys.stderr)
    if report.stale:
        print(f"run `{PROG} build` to regenerate them", file=sys.stderr)
    return 0 if report.ok else 1


def _handout(args: argparse.Namespace) -> int:
    handout = write_handout(args.root, args.dest, archive=args.zip, language=args.lang)
    print(f"wrote the student handout in {handout.folder} ({len(handout.files)} files)")
    if handout.archive:
        print(f"and {handout.archive}")
    return 0


def _teacher_kit(args: argparse.Namespace) -> int:
    kit = write_kit(args.root, args.dest, language=args.lang)
    print(f"wrote the nbgrader course directory in {kit.folder} ({len(kit.files)} files): "
          f"see {kit.folder / 'README.md'}")
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="The course's tooling, for teachers and maintainers.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    make = commands.add_parser("build", help="generate exercises/ and solutions/ from notebooks/",
                               description="Generate exercises/ and solutions/ from notebooks/.")
    make.add_argument("--check", action="store_true",
                      help="write nothing; fail when a generated notebook is stale")
    make.add_argument("--no-execute", action="store_true",
                      help="do not execute the solution notebooks")
    make.add_argument("--only", metavar="PATTERN",
                      help="build only the notebooks whose name contains PATTERN (one at least)")
    give = commands.add_parser("handout", help="write the student handout (no solutions)",
                               description="Write the student handout: no solution in it.")
    give.add_argument("dest", type=Path, metavar="DEST",
                      help="a new (or empty) folder outside the repository")
    give.add_argument("--zip", action="store_true", help="also write DEST.zip (a new file)")
    kit = commands.add_parser("teacher-kit", help="write an nbgrader course directory",
                              description="Write an nbgrader course directory, ready to grade.")
    kit.add_argument("dest", type=Path, metavar="DEST",
                     help="a new (or empty) folder outside the repository")
    for command in (give, kit):
        command.add_argument("--lang", choices=LANGUAGES, default=ENGLISH,
                             help="the edition: en (English, the default) or fr (French)")
    for command, run in ((make, _build), (give, _handout), (kit, _teacher_kit)):
        command.add_argument("--root", type=Path, default=Path.cwd(),
                             help="the clone of the course (default: the current folder)")
        command.set_defaults(run=run)
    return parser


if __name__ == "__main__":
    sys.exit(main())
