"""The course's command line: ``python -m ccd lab [ARGUMENTS]`` (JupyterLab as the course opens
it, :mod:`ccd.course.lab`), ``server-config FILE`` (its settings, for a hub), ``build``,
``handout DEST``, ``teacher-kit DEST``, ``hub-link HUB_URL REPO_URL`` (the students' link on
a JupyterHub), ``messages ACTION`` (the translators' review of the French edition) and
``class-report COURSE_DIR`` (what the class got wrong, :mod:`ccd.course.class_report`).

Every error is one line on stderr: exit status 2 for a command the tooling cannot carry
out as asked (bad option, bad folder), 1 for ``build --check`` finding stale notebooks
(or ``messages status`` finding something to review).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..messages import say
from .exchange import HUB_ROOT, Exchange
from .handout import write_handout
from .hub_link import hub_link
from .kit import write_kit
from .lab import open_lab, write_server_config
from .layout import ENGLISH, LANGUAGES, PACKAGE, SOURCES, CourseError, course_root, edition, sources

PROG = "python -m ccd"
USAGE_ERROR = 2


class _Parser(argparse.ArgumentParser):
    """argparse, with its errors on one line (no usage block) and exit status 2."""

    def error(self, message: str):
        self.exit(USAGE_ERROR, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def main(argv: list[str] | None = None) -> int:
    """Run the command line `argv` (default: ``sys.argv[1:]``); return the exit status."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ["lab"]:  # every argument after it is JupyterLab's, --help too
        return open_lab(argv[1:])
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
    for problem in report.stale if args.check else report.stale + report.review:
        print(problem, file=sys.stderr)
    if set(report.stale) - set(report.review):
        print(f"run `{PROG} build` to regenerate them", file=sys.stderr)
    return 0 if report.ok else 1


def _messages(args: argparse.Namespace) -> int:
    try:  # here, not above: only the maintainers' commands need Babel and nbgrader
        from ..messages import catalogues
        from .build import messages_folder, prose_to_review, stamp_edition
    except ModuleNotFoundError as missing:
        raise CourseError(f"the messages commands need {missing.name.split('.')[0]} (the "
                          "teacher extra): python -m pip install -e '.[teacher]'") from None
    args = _messages_arguments(args)
    locale = messages_folder(course_root(args.root, (PACKAGE, SOURCES)))
    if args.action == "update":
        print("\n".join(catalogues.update(locale)) or "every translation follows the English")
    elif args.action == "confirm":
        keys = catalogues.fuzzy_keys(args.lang, locale) if args.all else args.keys
        if not keys:
            raise CourseError("confirm which entries? give their keys, or --all")
        try:
            print(f"confirmed {len(catalogues.confirm(args.lang, keys, locale))} entries")
        except KeyError as error:
            raise CourseError(error.args[0]) from None
    elif args.action == "stamp":
        for path in _editions_to_stamp(args):
            print(f"stamped {stamp_edition(args.root.resolve(), path, set(args.cell) or None)}")
    if args.action != "status":
        for path in catalogues.compile_all(locale):
            print(f"wrote {path}")
        return 0
    found = catalogues.needing_review(locale) + catalogues.stale_compiled(locale) + [
        line for source in sources(args.root) for line in prose_to_review(args.root.resolve(),
                                                                          source)]
    print("\n".join(found) or "nothing to review", file=sys.stderr if found else sys.stdout)
    return 1 if found else 0


def _editions_to_stamp(args: argparse.Namespace) -> list[Path]:
    if args.all == bool(args.files):
        raise CourseError("stamp which French sources? give their paths, or --all")
    if args.all:
        return [edition(args.root / SOURCES, language) / source.name
                for source in sources(args.root) for language in LANGUAGES[1:]]
    return list(args.files)


def _handout(args: argparse.Namespace) -> int:
    handout = write_handout(args.root, args.dest, archive=args.zip, language=args.lang)
    print(f"wrote the student handout in {handout.folder} ({len(handout.files)} files)")
    if handout.archive:
        print(f"and {handout.archive}")
    return 0


def _teacher_kit(args: argparse.Namespace) -> int:
    if args.local_exchange and args.exchange:
        raise CourseError("--local-exchange puts the exchange in the kit: give no --exchange")
    exchange = Exchange(args.exchange or HUB_ROOT, args.course_id, args.local_exchange)
    kit = write_kit(args.root, args.dest, language=args.lang, exchange=exchange)
    print(f"wrote the nbgrader course directory in {kit.folder} ({len(kit.files)} files): "
          f"see {kit.folder / 'README.md'}")
    root = exchange.placed(kit.folder).root
    print(f"nbgrader's exchange: {root}")
    if not Path(root).is_dir():
        print(f"it does not exist yet: make it once, writable by all (sudo install -d -m 1777 "
              f"{root}), or use --local-exchange without a hub")
    return 0


def _server_config(args: argparse.Namespace) -> int:
    print(f"wrote the course's settings in {write_server_config(args.file)}")
    return 0


def _hub_link(args: argparse.Namespace) -> int:
    print(hub_link(args.hub_url, args.repo_url, args.lang, args.branch))
    return 0


def _class_report(args: argparse.Namespace) -> int:
    from ..messages import speaking
    from .class_report import write_class_report

    with speaking(args.lang):
        text, chart = write_class_report(args.course, args.chart)
        print(text)
        print(say("course.class_report.wrote", path=chart))
    return 0


def _class_report_parser(commands) -> argparse.ArgumentParser:
    report = commands.add_parser(
        "class-report", help="what the class got wrong, from nbgrader's graded notebooks",
        description="For each function, the students behind each mistake its check named, "
        "read from COURSE_DIR/autograded/; and one chart (PNG) of them.")
    report.add_argument("course", type=Path, metavar="COURSE_DIR",
                        help="the nbgrader course directory (the teacher kit), autograded")
    report.add_argument("--lang", choices=LANGUAGES, default=ENGLISH,
                        help="the language of the report: en (the default) or fr")
    report.add_argument("--chart", type=Path, metavar="PNG",
                        help="where to write the chart (default: COURSE_DIR/class_report.png)")
    report.set_defaults(run=_class_report)
    return report


def _parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="The course's command line: JupyterLab as the course "
                     "opens it, and the tooling of teachers and maintainers.")
    commands = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    commands.add_parser("lab", help="open JupyterLab as the course opens it (the arguments of "
                        "jupyter lab follow)", add_help=False).add_argument(
        "arguments", nargs=argparse.REMAINDER, help="the arguments of jupyter lab")
    config = commands.add_parser(
        "server-config", help="write the course's Jupyter server settings in FILE, for a hub",
        description="Write the settings of `python -m ccd lab` in a Jupyter server "
        "configuration file, keeping its other settings, for an environment whose every "
        "server is the course's (a hub's single-user environment: "
        "ENV/etc/jupyter/jupyter_server_config.json).")
    config.add_argument("file", type=Path, metavar="FILE",
                        help="the jupyter_server_config.json to write (made if missing)")
    config.set_defaults(run=_server_config)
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
    _exchange_options(kit)
    link = _hub_link_parser(commands)
    for command in (give, kit, link):
        command.add_argument("--lang", choices=LANGUAGES, default=ENGLISH,
                             help="the edition: en (English, the default) or fr (French)")
    words = _messages_parser(commands)
    link.set_defaults(run=_hub_link)
    _class_report_parser(commands)
    for command, run in ((make, _build), (give, _handout), (kit, _teacher_kit),
                         (words, _messages)):
        command.add_argument("--root", type=Path, default=Path.cwd(),
                             help="the clone of the course (default: the current folder)")
        command.set_defaults(run=run)
    return parser


def _exchange_options(kit: argparse.ArgumentParser) -> None:
    kit.add_argument("--exchange", metavar="ROOT",
                     help=f"nbgrader's exchange folder, shared by the hub's users "
                     f"(default: {HUB_ROOT}, nbgrader's)")
    kit.add_argument("--course-id", default=Exchange().course_id, metavar="ID",
                     help="nbgrader's course id (default: %(default)s)")
    kit.add_argument("--local-exchange", action="store_true",
                     help="without a hub: the exchange is the kit's folder DEST/exchange")


def _hub_link_parser(commands) -> argparse.ArgumentParser:
    link = commands.add_parser("hub-link", help="print the students' nbgitpuller link",
                               description="Print the nbgitpuller link that opens the "
                               "handout's first notebook on a JupyterHub.")
    link.add_argument("hub_url", metavar="HUB_URL", help="the hub, e.g. https://hub.example.org")
    link.add_argument("repo_url", metavar="REPO_URL",
                      help="a git repository of the handout (python -m ccd handout)")
    link.add_argument("--branch", help="the repository's branch (default: its own default)")
    return link


MESSAGES_HELP = """ACTION is one of:
  status   list what a translator has to review (what `build --check` lists)
  update   bring ccd/messages/locale/fr/LC_MESSAGES/ccd.po in line with the English
           (ccd/messages/locale/ccd.pot): an entry whose English changed is marked fuzzy
  confirm  LANG KEY... (or LANG --all): mark reviewed translations as no longer fuzzy
  stamp    FILE... [--cell N] (or --all): record that the Markdown cells of French sources
           translate today's English cells
  compile  write the compiled catalogues (.mo) the package reads
update, confirm and stamp compile the catalogues too."""


def _messages_parser(commands) -> argparse.ArgumentParser:
    words = commands.add_parser("messages", help="review the translations (French edition)",
                                description="Review the translations of the messages and "
                                "of the notebooks' prose.", epilog=MESSAGES_HELP,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    words.add_argument("action", choices=("status", "update", "confirm", "stamp", "compile"),
                       metavar="ACTION")
    words.add_argument("items", nargs="*", metavar="ARG",
                       help="confirm: LANG then KEYs; stamp: the French sources")
    words.add_argument("--all", action="store_true",
                       help="confirm every fuzzy entry, or stamp every French source")
    words.add_argument("--cell", type=int, action="append", default=[], metavar="N",
                       help="stamp: only the cell N (1 for the first; may be repeated)")
    return words


def _messages_arguments(args: argparse.Namespace) -> argparse.Namespace:
    if args.action == "confirm":
        if not args.items or args.items[0] not in LANGUAGES[1:]:
            raise CourseError(f"confirm needs a language first: {', '.join(LANGUAGES[1:])}")
        args.lang, args.keys = args.items[0], args.items[1:]
    elif args.action == "stamp":
        args.files = [Path(item) for item in args.items]
    elif args.items:
        raise CourseError(f"messages {args.action} takes no argument")
    return args


if __name__ == "__main__":
    sys.exit(main())
