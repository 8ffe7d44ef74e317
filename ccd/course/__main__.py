"""Command line of the course tooling: ``python -m ccd build|handout``."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from .build import build
from .handout import write_handout


def main(argv: list[str] | None = None) -> int:
    """Run ``build`` or ``handout``; return the exit status."""
    args = _parser().parse_args(argv)
    if args.command == "build":
        report = build(args.root, check=args.check, execute=not args.no_execute, only=args.only)
        for path in report.written:
            print(f"wrote {path}")
        for problem in report.stale:
            print(problem, file=sys.stderr)
        if report.stale:
            print("run `python -m ccd build` to regenerate them", file=sys.stderr)
        return 0 if report.ok else 1
    handout = write_handout(args.root, args.dest, archive=args.zip)
    print(f"wrote the student handout in {handout.folder} ({len(handout.files)} files)")
    if handout.archive:
        print(f"and {handout.archive}")
    return 0


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m ccd", description=__doc__)
    parser.add_argument("--root", type=Path, default=Path.cwd(),
                        help="the course repository (default: the current folder)")
    commands = parser.add_subparsers(dest="command", required=True)
    make = commands.add_parser("build", help="generate exercises/ and solutions/ from notebooks/")
    make.add_argument("--check", action="store_true",
                      help="write nothing; fail when a generated notebook is stale")
    make.add_argument("--no-execute", action="store_true",
                      help="do not execute the solution notebooks")
    make.add_argument("--only", help="build only the notebooks whose name contains this text")
    give = commands.add_parser("handout", help="write the student handout (no solutions)")
    give.add_argument("dest", type=Path, help="a new folder for the handout")
    give.add_argument("--zip", action="store_true", help="also write DEST.zip")
    return parser


if __name__ == "__main__":
    sys.exit(main())
