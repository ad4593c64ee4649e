"""The `grader` command. It only parses arguments and calls the library; every error
becomes a one-line message and an exit code here, and nowhere else.

Exit codes: 0 done (whatever the score); 1 an answer or submission could not be read;
2 bad arguments or a bad problem file; 3 an internal error (a bug: please report it).
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Sequence
from pathlib import Path

from grader import __version__
from grader.errors import GraderError, ProblemError, UsageError


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # argparse's own exit would bypass our codes
        raise UsageError(f"{message} (see '{self.prog} --help')")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="grader", description="Step-by-step autograder for Computer "
                     "Graphics algorithms (DDA, Bresenham, midpoint circle and ellipse, ...).")
    parser.add_argument("--version", action="version", version=f"cg-grader {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    p = sub.add_parser("solve", help="print a problem's reference trace (the answer key)")
    p.add_argument("problem", help="a problem file (YAML)")
    p.add_argument("--format", choices=("text", "csv", "json", "md"), default="text")
    p.set_defaults(run=cmd_solve)

    p = sub.add_parser("template", help="write a blank answer file with the right headers")
    p.add_argument("problem", help="a problem file (YAML)")
    p.add_argument("--format", choices=("csv", "json"), default="csv")
    p.add_argument("-o", "--output", help="write here instead of standard output")
    p.set_defaults(run=cmd_template)

    p = sub.add_parser("check", help="grade one answer against one problem")
    p.add_argument("problem", help="a problem file (YAML)")
    p.add_argument("answer", help="the answer: CSV, JSON or XLSX")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    p.add_argument("--html", metavar="FILE", help="also write a one-answer HTML report")
    p.set_defaults(run=cmd_check)

    p = sub.add_parser("grade", help="grade a class: reports, grades.csv, results.json")
    p.add_argument("--problems", nargs="+", required=True, metavar="PATH",
                   help="problem files or folders")
    p.add_argument("--submissions", required=True, metavar="DIR|ZIP",
                   help="a folder (one sub-folder or JSON file per student) or a zip")
    p.add_argument("--out", metavar="DIR", help="output folder (default reports/<name>/)")
    p.add_argument("--roster", metavar="CSV", help="roster: id, name, email, section, ...")
    p.add_argument("--jobs", type=int, metavar="N", help="processes (default: the cores)")
    p.set_defaults(run=cmd_grade)

    p = sub.add_parser("validate", help="check problem files (files and folders)")
    p.add_argument("paths", nargs="+", metavar="PATH")
    p.set_defaults(run=cmd_validate)

    p = sub.add_parser("demo", help="grade the bundled example class into reports/demo/")
    p.add_argument("--out", default=str(Path("reports") / "demo"), help="output folder")
    p.set_defaults(run=cmd_demo)
    return parser


def cmd_solve(args: argparse.Namespace) -> int:
    from grader.problem import load_problem
    from grader.tables import render

    _write_stdout(render(load_problem(args.problem), args.format))
    return 0


def cmd_template(args: argparse.Namespace) -> int:
    from grader.files import write_atomic
    from grader.problem import load_problem
    from grader.tables import render_template

    text = render_template(load_problem(args.problem), args.format)
    if args.output:
        write_atomic(args.output, text)
        print(f"wrote {args.output}", file=sys.stderr)
    else:
        _write_stdout(text)
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    from grader.answers import read_answer
    from grader.grade import grade
    from grader.problem import load_problem
    from grader.report import render_json, render_terminal, use_colour

    problem = load_problem(args.problem)
    result = grade(problem, read_answer(args.answer, problem))
    if args.html:
        from grader.files import write_atomic
        from grader.report import render_html

        write_atomic(args.html, render_html([result], heading=f"{problem.title}: your answer"))
    if args.json:
        _write_stdout(render_json(result))
    else:
        _write_stdout(render_terminal(result, colour=use_colour(sys.stdout)))
    if args.html:
        print(f"wrote {args.html}", file=sys.stderr)
    return 0


def cmd_grade(args: argparse.Namespace) -> int:
    from grader.batch import grade_folder
    from grader.reports import write_reports

    if args.jobs is not None and args.jobs < 1:
        raise UsageError(f"--jobs must be 1 or more, not {args.jobs}")
    source = Path(args.submissions)
    out = Path(args.out) if args.out else Path("reports") / (source.stem or "class")
    result = grade_folder(args.problems, source, roster=args.roster, jobs=args.jobs,
                          progress=_progress(sys.stderr))
    write_reports(result, out)
    counts: dict[str, int] = {}
    for f in result.files:
        counts[f.status] = counts.get(f.status, 0) + 1
    summary = ", ".join(f"{n} {status}" for status, n in sorted(counts.items()))
    print(f"Graded {len(result.students)} students; files: {summary or 'none'}.")
    print(f"Reports written to {out}{os.sep}: open {out / 'index.html'}")
    return 0


def _progress(stream):  # noqa: ANN001, ANN202 - a small closure over the stream
    """A progress bar on a terminal; plain lines (every 10%) otherwise."""
    tty = hasattr(stream, "isatty") and stream.isatty()
    state = {"last": -1}

    def report(done: int, total: int) -> None:
        if total == 0:
            return
        share = done * 100 // total
        if tty:
            bar = "#" * (share // 4)
            stream.write(f"\rgrading {bar:<25} {done}/{total}")
            if done == total:
                stream.write("\n")
            stream.flush()
        elif share // 10 != state["last"] // 10 or done == total:
            state["last"] = share
            stream.write(f"graded {done}/{total} students\n")
            stream.flush()

    return report


def cmd_validate(args: argparse.Namespace) -> int:
    from grader.errors import ProblemFileErrors
    from grader.problem import load_problems
    from grader.selftest import self_test

    loaded, issues = load_problems(args.paths)
    problems = []
    for problem in loaded:
        failures = self_test(problem)
        if failures:
            issues.extend(failures)
            continue
        problems.append(problem)
        print(f"ok  {problem.path}  ({problem.id}, {problem.kind}, {len(problem.trace.rows)} rows,"
              " answer key earns full marks)")
    if issues:
        raise ProblemFileErrors(issues)
    if not loaded:
        raise ProblemError("no problem files (*.yaml, *.yml) found", source=" ".join(args.paths))
    print(f"{len(problems)} problem file{'s' if len(problems) != 1 else ''} valid")
    return 0


def cmd_demo(args: argparse.Namespace) -> int:
    from grader.demo import run_demo

    index = run_demo(args.out, progress=_progress(sys.stderr))
    print(f"Graded the bundled example class; reports written to {index.parent}{os.sep}")
    print(f"Open {index} in a browser (answer keys: {index.parent / 'answer-keys.html'}).")
    return 0


def _write_stdout(text: str) -> None:
    sys.stdout.write(text)
    sys.stdout.flush()


def main(argv: Sequence[str] | None = None) -> int:
    try:
        args = build_parser().parse_args(argv)
        return args.run(args)
    except GraderError as exc:
        for line in str(exc).splitlines():
            print(f"grader: error: {line}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("grader: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # `grader solve ... | head`: the reader left; that is not an error of ours.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    except Exception as exc:  # a bug: one line, never a traceback, unless asked for
        if os.environ.get("GRADER_DEBUG"):
            raise
        print(f"grader: internal error: {type(exc).__name__}: {exc} "
              "(set GRADER_DEBUG=1 for details, and please report it)", file=sys.stderr)
        return 3
