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

    p = sub.add_parser("export", help="grades in an LMS's import format")
    p.add_argument("--results", required=True, metavar="DIR", help="a grade output folder")
    p.add_argument("--to", required=True, choices=("canvas", "moodle", "blackboard"))
    p.add_argument("--gradebook", metavar="FILE",
                   help="the LMS's own gradebook export to fill in (Canvas)")
    p.add_argument("--column", metavar="NAME", help="the gradebook column to fill")
    p.add_argument("--moodle-id", default="email", choices=("email", "username", "idnumber"),
                   help="how Moodle identifies students (default email)")
    p.add_argument("--problem", metavar="ID", help="export one problem's score, not the total")
    p.add_argument("--scale-to", type=float, metavar="POINTS", help="rescale to N points")
    p.add_argument("--bom", action="store_true", help="start the file with a UTF-8 BOM (Excel)")
    p.add_argument("-o", "--output", required=True, metavar="FILE", help="'-' for stdout")
    p.set_defaults(run=cmd_export)

    p = sub.add_parser("upload", help="post grades to an LMS (canvas)")
    up = p.add_subparsers(dest="lms", metavar="LMS", parser_class=_Parser)
    up.required = True
    c = up.add_parser("canvas", help="post grades and a feedback comment via Canvas's API")
    c.add_argument("--results", required=True, metavar="DIR", help="a grade output folder")
    c.add_argument("--api-url", required=True, metavar="URL", help="e.g. https://canvas.example.edu")
    c.add_argument("--course", required=True, metavar="ID")
    c.add_argument("--assignment", required=True, metavar="ID")
    c.add_argument("--token-env", default="CANVAS_TOKEN", metavar="VAR",
                   help="the environment variable holding the API token (default CANVAS_TOKEN)")
    c.add_argument("--dry-run", action="store_true", help="print what would be sent; send nothing")
    c.add_argument("--missing-as-zero", action="store_true",
                   help="post 0 for students with no submission (default: skip them)")
    c.add_argument("--no-comments", action="store_true", help="post grades only")
    c.set_defaults(run=cmd_upload_canvas)

    p = sub.add_parser("gradescope", help="run as a Gradescope autograder")
    p.add_argument("--problems", default="/autograder/source/problems", metavar="PATH")
    p.add_argument("--submission", default="/autograder/submission", metavar="DIR")
    p.add_argument("--results", default="/autograder/results/results.json", metavar="FILE")
    p.add_argument("--visibility", choices=("visible", "hidden", "after_due_date",
                                            "after_published"))
    p.set_defaults(run=cmd_gradescope)

    p = sub.add_parser("gradescope-bundle", help="build a Gradescope autograder zip")
    p.add_argument("--problems", nargs="+", required=True, metavar="PATH")
    p.add_argument("-o", "--output", required=True, metavar="ZIP")
    p.add_argument("--source", metavar="DIR", help="this package's source (default: found)")
    p.add_argument("--visibility", default="visible",
                   choices=("visible", "hidden", "after_due_date", "after_published"))
    p.set_defaults(run=cmd_gradescope_bundle)

    p = sub.add_parser("prairielearn", help="run as a PrairieLearn external grader")
    p.add_argument("--problems", default="/grade/tests", metavar="PATH")
    p.add_argument("--submission", default="/grade/student", metavar="DIR")
    p.add_argument("--results", default="/grade/results/results.json", metavar="FILE")
    p.set_defaults(run=cmd_prairielearn)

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


def cmd_export(args: argparse.Namespace) -> int:
    from grader.lms.export import export, export_file, read_results

    def warn(line: str) -> None:
        print(f"grader: warning: {line}", file=sys.stderr)

    options = {"moodle_id": args.moodle_id, "problem": args.problem, "scale_to": args.scale_to,
               "bom": args.bom, "warn": warn}
    if args.output == "-":
        gradebook = None
        if args.gradebook:
            try:
                gradebook = Path(args.gradebook).read_bytes()
            except OSError as exc:
                raise UsageError(f"cannot read the gradebook: {exc.strerror or exc}",
                                 source=args.gradebook) from None
        data = export(read_results(args.results), args.to, gradebook=gradebook,
                      column=args.column, gradebook_name=args.gradebook or "gradebook",
                      **options)
        sys.stdout.buffer.write(data)
        sys.stdout.flush()
        return 0
    path = export_file(args.results, args.to, args.output, gradebook=args.gradebook,
                       column=args.column, **options)
    print(f"wrote {path}", file=sys.stderr)
    return 0


def cmd_upload_canvas(args: argparse.Namespace) -> int:
    from grader.lms.canvas_api import read_results, upload

    token = os.environ.get(args.token_env, "")
    report = upload(read_results(args.results), api_url=args.api_url, course=args.course,
                    assignment=args.assignment, token=token, dry_run=args.dry_run,
                    missing_as_zero=args.missing_as_zero, comments=not args.no_comments)
    del report  # upload() printed its progress and summary
    return 0


def cmd_gradescope(args: argparse.Namespace) -> int:
    from grader.lms.gradescope import run_gradescope

    run_gradescope(args.problems, args.submission, args.results, visibility=args.visibility,
                   log=lambda line: print(line, file=sys.stderr))
    return 0


def cmd_gradescope_bundle(args: argparse.Namespace) -> int:
    from grader.lms.gradescope import build_bundle

    path = build_bundle(args.problems, args.output, package_source=args.source,
                        visibility=args.visibility)
    print(f"wrote {path}: upload it as the assignment's autograder")
    return 0


def cmd_prairielearn(args: argparse.Namespace) -> int:
    from grader.lms.prairielearn import run_prairielearn

    run_prairielearn(args.problems, args.submission, args.results,
                     log=lambda line: print(line, file=sys.stderr))
    return 0  # PrairieLearn reads results.json only after a clean exit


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
