"""`grader.lms.canvas_api`: against a small stand-in Canvas served on 127.0.0.1 by the tests.

The stand-in records every request (method, path, query, form body, Authorization header),
answers a bounded number of them, and shuts itself down after a few seconds whatever happens.
"""

from __future__ import annotations

import json
import threading
import urllib.parse
from collections.abc import Iterator
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, HTTPServer
from typing import Any

import pytest

from grader.errors import UsageError
from grader.lms import canvas_api
from grader.lms.canvas_api import MARKER, feedback_comment, upload

TOKEN = "s3cret-T0KEN-abc123"
COURSE, ASSIGNMENT = "101", "555"
MAX_REQUESTS = 300
LIFETIME = 20.0  # seconds


@dataclass
class Seen:
    method: str
    path: str
    query: dict[str, list[str]]
    form: list[tuple[str, str]]
    auth: str | None


@dataclass
class FakeCanvas:
    """The state and the behaviour of the stand-in."""

    users: dict[str, dict[str, Any]] = field(default_factory=dict)   # user id -> user
    comments: dict[str, list[str]] = field(default_factory=dict)
    grades: dict[str, str] = field(default_factory=dict)
    per_page: int = 100
    bulk_status: int | None = None          # e.g. 403: bulk refused
    progress_steps: int = 2                 # polls before the job completes
    progress_fail_ids: tuple[str, ...] = ()
    throttle: int = 0                       # the first N requests get 429 + Retry-After
    throttle_403: bool = False              # ...or 403 "Rate Limit Exceeded"
    remaining: float | None = None          # X-Rate-Limit-Remaining to send
    points_possible: float = 10
    seen: list[Seen] = field(default_factory=list)
    polls: int = 0
    lock: threading.Lock = field(default_factory=threading.Lock)

    def add(self, uid: str, sis: str = "", login: str = "") -> None:
        self.users[uid] = {"id": int(uid), "sis_user_id": sis or None, "login_id": login}
        self.comments.setdefault(uid, [])

    def submission(self, uid: str) -> dict[str, Any]:
        return {"user_id": int(uid), "assignment_id": int(ASSIGNMENT),
                "score": None if uid not in self.grades else float(self.grades[uid]),
                "submission_comments": [{"id": i, "comment": c}
                                        for i, c in enumerate(self.comments[uid])],
                "user": self.users[uid]}

    def find(self, key: str) -> str | None:
        key = urllib.parse.unquote(key)
        if key in self.users:
            return key
        for uid, u in self.users.items():
            if key in (f"sis_user_id:{u['sis_user_id']}", f"sis_login_id:{u['login_id']}"):
                return uid
        return None


def _handler(state: FakeCanvas, server_box: list[HTTPServer]) -> type[BaseHTTPRequestHandler]:
    class Handler(BaseHTTPRequestHandler):
        def log_message(self, *args: Any) -> None:  # keep the test output quiet
            pass

        def _reply(self, status: int, doc: Any = None, headers: dict[str, str] | None = None,
                   text: str | None = None) -> None:
            body = (text if text is not None else json.dumps(doc)).encode()
            self.send_response(status)
            self.send_header("Content-Type", "text/html" if text is not None
                             else "application/json; charset=utf-8")
            self.send_header("Content-Length", str(len(body)))
            if state.remaining is not None:
                self.send_header("X-Rate-Limit-Remaining", str(state.remaining))
            for k, v in (headers or {}).items():
                self.send_header(k, v)
            self.end_headers()
            self.wfile.write(body)

        def _handle(self) -> None:
            parts = urllib.parse.urlsplit(self.path)
            length = int(self.headers.get("Content-Length") or 0)
            body = self.rfile.read(length).decode() if length else ""
            with state.lock:
                state.seen.append(Seen(self.command, parts.path,
                                       urllib.parse.parse_qs(parts.query),
                                       urllib.parse.parse_qsl(body),
                                       self.headers.get("Authorization")))
                count = len(state.seen)
            if count > MAX_REQUESTS:
                self._reply(503, {"errors": [{"message": "too many requests in a test"}]})
                threading.Thread(target=server_box[0].shutdown, daemon=True).start()
                return
            if count <= state.throttle:
                if state.throttle_403:
                    self._reply(403, text="403 Forbidden (Rate Limit Exceeded)",
                                headers={"X-Rate-Limit-Remaining": "0.0"})
                else:
                    self._reply(429, {"errors": [{"message": "slow down"}]},
                                headers={"Retry-After": "3"})
                return
            if self.headers.get("Authorization") != f"Bearer {TOKEN}":
                self._reply(401, {"errors": [{"message": "Invalid access token."}]},
                            headers={"WWW-Authenticate": 'Bearer realm="canvas-lms"'})
                return
            self._route(parts, dict(urllib.parse.parse_qsl(body)))

        def _route(self, parts: urllib.parse.SplitResult, form: dict[str, str]) -> None:
            path, query = parts.path, urllib.parse.parse_qs(parts.query)
            seg = path.strip("/").split("/")
            missing = {"errors": [{"message": "The specified resource does not exist."}]}
            if seg[:3] == ["api", "v1", "progress"] and len(seg) == 4:
                state.polls += 1
                if state.polls < state.progress_steps:
                    return self._reply(200, {"id": 7, "workflow_state": "running",
                                             "completion": 50})
                if state.progress_fail_ids:
                    ids = ", ".join(f"'{i}'" for i in state.progress_fail_ids)
                    return self._reply(200, {"id": 7, "workflow_state": "failed",
                                             "message": f"Couldn't find User(s) with API ids "
                                                        f"{ids}"})
                return self._reply(200, {"id": 7, "workflow_state": "completed",
                                         "completion": 100})
            if seg[:3] != ["api", "v1", "courses"] or len(seg) < 4 or seg[3] != COURSE:
                return self._reply(404, missing)
            if len(seg) == 4:
                return self._reply(200, {"id": int(COURSE), "name": "Computer Graphics"})
            if seg[4] != "assignments" or len(seg) < 6 or seg[5] != ASSIGNMENT:
                return self._reply(404, missing)
            if len(seg) == 6:
                return self._reply(200, {"id": int(ASSIGNMENT), "name": "Lab 3",
                                         "points_possible": state.points_possible,
                                         "published": True, "grading_type": "points"})
            if seg[6:] == ["submissions"] and self.command == "GET":
                ids = sorted(state.users)
                page = int(query.get("page", ["1"])[0])
                chunk = ids[(page - 1) * state.per_page: page * state.per_page]
                headers = {}
                if page * state.per_page < len(ids):
                    here = f"http://127.0.0.1:{self.server.server_address[1]}{path}"
                    headers["Link"] = (f'<{here}?page={page + 1}&per_page={state.per_page}>; '
                                       f'rel="next", <{here}?page=1>; rel="first"')
                return self._reply(200, [state.submission(u) for u in chunk], headers)
            if seg[6:] == ["submissions", "update_grades"] and self.command == "POST":
                if state.bulk_status:
                    return self._reply(state.bulk_status, {"errors": [
                        {"message": "user not authorized to perform that action"}]})
                for key, value in form.items():
                    uid_key, _, rest = key.removeprefix("grade_data[").partition("]")
                    uid = state.find(uid_key)
                    if uid is None:
                        continue
                    if rest == "[posted_grade]":
                        state.grades[uid] = value
                    elif rest == "[text_comment]":
                        state.comments[uid].append(value)
                return self._reply(200, {"id": 7, "workflow_state": "queued",
                                         "url": "http://127.0.0.1/api/v1/progress/7"})
            if len(seg) == 8 and seg[6] == "submissions":
                uid = state.find(seg[7])
                if uid is None:
                    return self._reply(404, missing)
                if self.command == "PUT":
                    if "submission[posted_grade]" in form:
                        state.grades[uid] = form["submission[posted_grade]"]
                    if "comment[text_comment]" in form:
                        state.comments[uid].append(form["comment[text_comment]"])
                return self._reply(200, state.submission(uid))
            return self._reply(404, missing)

        def do_GET(self) -> None:  # http.server names it so
            self._handle()

        def do_POST(self) -> None:
            self._handle()

        def do_PUT(self) -> None:
            self._handle()

    return Handler


@pytest.fixture
def canvas() -> Iterator[tuple[FakeCanvas, str]]:
    """A stand-in Canvas on 127.0.0.1 (an ephemeral port) and its URL."""
    state = FakeCanvas()
    box: list[HTTPServer] = []
    server = HTTPServer(("127.0.0.1", 0), _handler(state, box))
    box.append(server)
    server.timeout = 1
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05},
                              daemon=True)
    thread.start()
    stopper = threading.Timer(LIFETIME, server.shutdown)
    stopper.daemon = True
    stopper.start()
    try:
        yield state, f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        stopper.cancel()
        server.shutdown()
        server.server_close()
        thread.join(5)


def _student(sid: str, total: float, status: str = "graded", **extra: Any) -> dict[str, Any]:
    problems: dict[str, Any] = {
        "p1": {"problem": "p1", "score": total, "max_score": 10,
               "first_mistake": None if total == 10 else
               {"index": 3, "row": 4, "k": 3, "status": "wrong",
                "message": "p should be -2, got 6"},
               "diagnoses": [] if total == 10 else [{"code": "sign_error", "message": "",
                                                     "rows": [4]}]},
    }
    if status == "no submission":
        problems = {"p1": {"status": "not submitted", "reason": "not submitted"}}
    return {"student": sid, "name": "", "total": total, "max_total": 10, "status": status,
            "problems": problems, **extra}


def _results(*students: dict[str, Any]) -> dict[str, Any]:
    return {"problems": [{"id": "p1", "title": "Bresenham (2,3)-(11,8)", "max_score": 10}],
            "students": list(students), "files": []}


def _run(url: str, results: dict[str, Any], **kw: Any) -> tuple[canvas_api.UploadReport,
                                                                list[str], list[float]]:
    lines: list[str] = []
    waits: list[float] = []
    kw.setdefault("token", TOKEN)
    report = upload(results, api_url=url, course=COURSE, assignment=ASSIGNMENT,
                    out=lines.append, sleep=waits.append, timeout=5, **kw)
    return report, lines, waits


def _no_token(state: FakeCanvas, lines: list[str], error: str = "") -> None:
    assert all(TOKEN not in line for line in lines)
    assert TOKEN not in error
    assert all(s.auth in (None, f"Bearer {TOKEN}") for s in state.seen)
    assert all(TOKEN not in json.dumps(s.query) + json.dumps(s.form) for s in state.seen)


def test_bulk_upload_polls_progress_and_posts_comments(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.add("4711")
    state.add("4712")
    report, lines, waits = _run(url, _results(_student("4711", 7.5), _student("4712", 10)))
    assert report.method == "bulk"
    assert [s.outcome for s in report.students] == ["posted", "posted"]
    assert state.grades == {"4711": "7.5", "4712": "10"}
    assert len(state.comments["4711"]) == 1 and len(state.comments["4712"]) == 1
    assert state.comments["4711"][0].startswith("cg-grader: 7.5/10 (p1 7.5/10) [cg-grader #")
    assert "first mistake at row 4: p should be -2, got 6" in state.comments["4711"][0]
    posts = [s for s in state.seen if s.method == "POST"]
    assert len(posts) == 1
    assert posts[0].path == f"/api/v1/courses/{COURSE}/assignments/{ASSIGNMENT}/submissions/" \
                            "update_grades"
    form = dict(posts[0].form)
    assert form["grade_data[4711][posted_grade]"] == "7.5"
    assert form["grade_data[4712][text_comment]"].startswith("cg-grader: 10/10")
    polls = [s for s in state.seen if s.path == "/api/v1/progress/7"]
    assert len(polls) == 2 and len(waits) == 2     # running, then completed
    assert all(s.auth == f"Bearer {TOKEN}" for s in state.seen)
    listing = [s for s in state.seen if s.path.endswith("/submissions") and s.method == "GET"]
    assert listing[0].query["include[]"] == ["submission_comments", "user"]
    assert "2 posted" in lines[-1]
    _no_token(state, lines)


def test_rerun_does_not_duplicate_comments(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.add("4711")
    results = _results(_student("4711", 7.5))
    _run(url, results)
    report, lines, _ = _run(url, results)
    assert len(state.comments["4711"]) == 1
    assert report.students[0].outcome == "posted" and not report.students[0].comment_sent
    second = [s for s in state.seen if s.method == "POST"][-1]
    assert [k for k, _ in second.form] == ["grade_data[4711][posted_grade]"]
    assert "1 already on Canvas" in lines[-1]
    # a changed grade is new feedback: its comment is posted once more
    _run(url, _results(_student("4711", 8)))
    assert len(state.comments["4711"]) == 2
    assert state.grades["4711"] == "8"


def test_fallback_to_per_student_put(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.bulk_status = 403
    state.add("4711")
    state.add("4712", sis="S2")
    results = _results(_student("4711", 7.5), _student("bob", 5, sis_id="S2"))
    report, lines, _ = _run(url, results)
    assert report.method == "per-student"
    puts = [s for s in state.seen if s.method == "PUT"]
    assert [p.path.rsplit("/", 1)[1] for p in puts] == ["4711", "4712"]
    assert dict(puts[0].form)["submission[posted_grade]"] == "7.5"
    assert dict(puts[1].form)["comment[text_comment]"].startswith("cg-grader: 5/10")
    assert state.grades == {"4711": "7.5", "4712": "5"}
    assert any("bulk grading not allowed (403)" in line for line in lines)
    # re-running the fallback does not duplicate either
    _run(url, results)
    assert [len(state.comments[u]) for u in ("4711", "4712")] == [1, 1]
    _no_token(state, lines)


def test_pagination_follows_the_link_header(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.per_page = 2
    for uid in ("1", "2", "3"):
        state.add(uid)
    state.comments["3"].append("old note")
    results = _results(*(_student(uid, 6) for uid in ("1", "2", "3")))
    _run(url, results)                                 # posts the comments
    state.seen.clear()
    report, _, _ = _run(url, results)
    pages = [s for s in state.seen if s.method == "GET" and s.path.endswith("/submissions")]
    assert [s.query.get("page") for s in pages] == [None, ["2"]]
    # every student was found in the two pages: no per-student look-up, no duplicate comment
    assert not [s for s in state.seen if s.method == "GET" and s.path[-1].isdigit()
                and "/submissions/" in s.path]
    assert [len(state.comments[u]) for u in ("1", "2", "3")] == [1, 1, 2]
    assert not any(s.comment_sent for s in report.students)


def test_429_retry_after_then_success(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.throttle = 2
    state.add("4711")
    report, lines, waits = _run(url, _results(_student("4711", 9)))
    assert waits[:2] == [3.0, 3.0]                    # Retry-After honoured, twice
    assert report.students[0].outcome == "posted"
    assert state.grades == {"4711": "9"}
    assert sum("rate limited" in line for line in lines) == 2


def test_403_rate_limit_backs_off_and_gives_up(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.throttle, state.throttle_403 = 50, True
    state.add("4711")
    with pytest.raises(UsageError, match="throttling") as info:
        _run(url, _results(_student("4711", 9)), max_retries=3)
    assert len(state.seen) == 4                        # 1 + 3 retries, then a clear error
    assert TOKEN not in str(info.value)


def test_low_rate_limit_remaining_slows_down(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.remaining = 40.0
    state.add("4711")
    _, _, waits = _run(url, _results(_student("4711", 9)), poll_interval=0)
    assert waits and all(w == pytest.approx(6.0) for w in waits if w)


def test_bad_token_is_a_clear_error(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.add("4711")
    with pytest.raises(UsageError) as info:
        _run(url, _results(_student("4711", 9)), token="wrong-token")
    message = str(info.value)
    assert "refused the token" in message and "401" in message and "\n" not in message
    assert "wrong-token" not in message
    assert not [s for s in state.seen if s.method != "GET"]


def test_unknown_course_and_assignment(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    with pytest.raises(UsageError, match="no course 999"):
        upload(_results(_student("1", 1)), api_url=url, course="999", assignment=ASSIGNMENT,
               token=TOKEN, out=lambda _: None, sleep=lambda _: None)
    with pytest.raises(UsageError, match="course 101 has no assignment 1"):
        upload(_results(_student("1", 1)), api_url=url + "/api/v1/", course=COURSE,
               assignment="1", token=TOKEN, out=lambda _: None, sleep=lambda _: None)
    assert not [s for s in state.seen if s.method != "GET"]


def test_dry_run_sends_nothing(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    results = _results(_student("4711", 7.5), _student("4712", 0, status="no submission"))
    report, lines, _ = _run(url, results, dry_run=True, token=None)
    assert state.seen == []
    assert report.method == "dry run"
    line = next(x for x in lines if x.startswith("4711"))
    assert "grade 7.5 of 10" in line and "cg-grader: 7.5/10 (p1 7.5/10)" in line
    assert any(x.startswith("4712") and "skipped: no submission" in x for x in lines)


def test_no_submission_skipped_unless_zero_is_asked(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.add("4711")
    state.add("4712")
    results = _results(_student("4711", 7.5), _student("4712", 0, status="no submission"))
    report, lines, _ = _run(url, results)
    assert state.grades == {"4711": "7.5"}
    assert report.students[1].outcome == "skipped"
    assert "4712: skipped: no submission" in lines
    _run(url, results, missing_as_zero=True)
    assert state.grades["4712"] == "0"
    assert state.comments["4712"][0].startswith("cg-grader: 0/10 (p1 -)")


def test_unknown_student_and_failed_job(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.add("4711")
    state.add("4712")
    state.progress_fail_ids = ("4712",)
    results = _results(_student("4711", 7.5), _student("4712", 3), _student("9999", 1),
                       _student("jdoe", 1))
    report, _, _ = _run(url, results)
    outcome = {s.student: (s.outcome, s.reason) for s in report.students}
    assert outcome["4711"][0] == "posted"
    assert outcome["4712"] == ("failed", "Canvas could not find this user")
    assert outcome["9999"][0] == "failed" and "no such student" in outcome["9999"][1]
    assert outcome["jdoe"][0] == "skipped" and "no Canvas user id" in outcome["jdoe"][1]
    form = dict(next(s for s in state.seen if s.method == "POST").form)
    assert not any("9999" in k for k in form)


def test_percentages_when_the_assignment_has_other_points(
        canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.points_possible = 20
    state.add("4711")
    report, _, _ = _run(url, _results(_student("4711", 7.5)))
    assert state.grades["4711"] == "75%"
    assert any("percentages" in w for w in report.warnings)


def test_not_canvas_and_bad_urls(canvas: tuple[FakeCanvas, str]) -> None:
    _, url = canvas
    for bad in ("ftp://example.edu", "school.instructure.com", "http://canvas.example.edu",
                "https://user:pw@x.edu"):
        with pytest.raises(UsageError):
            upload(_results(), api_url=bad, course=COURSE, assignment=ASSIGNMENT, token=TOKEN,
                   out=lambda _: None, sleep=lambda _: None)
    with pytest.raises(UsageError, match="course id must be"):
        upload(_results(), api_url=url, course="CG 101", assignment=ASSIGNMENT, token=TOKEN,
               out=lambda _: None)


def test_network_failure_is_a_clear_error() -> None:
    import socket

    with socket.socket() as s:               # a loopback port nobody listens on
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    with pytest.raises(UsageError, match="cannot reach Canvas at 127.0.0.1") as info:
        upload(_results(_student("1", 1)), api_url=f"http://127.0.0.1:{port}", course=COURSE,
               assignment=ASSIGNMENT, token=TOKEN, out=lambda _: None, timeout=2)
    assert TOKEN not in str(info.value)


def test_non_canvas_server_is_named() -> None:
    """A web server that is not Canvas: a 404 page in HTML."""
    class Plain(BaseHTTPRequestHandler):
        def log_message(self, *args: Any) -> None:
            pass

        def do_GET(self) -> None:
            body = b"<html>not found</html>"
            self.send_response(404)
            self.send_header("Content-Type", "text/html")
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

    server = HTTPServer(("127.0.0.1", 0), Plain)
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05},
                              daemon=True)
    thread.start()
    try:
        with pytest.raises(UsageError, match="does not look like a Canvas API"):
            upload(_results(_student("1", 1)), api_url=f"http://127.0.0.1:"
                   f"{server.server_address[1]}", course=COURSE, assignment=ASSIGNMENT,
                   token=TOKEN, out=lambda _: None, timeout=5)
    finally:
        server.shutdown()
        server.server_close()
        thread.join(5)


def test_feedback_comment_marker_is_stable() -> None:
    student = _student("4711", 7.5)
    first, again = feedback_comment(student), feedback_comment(dict(student))
    assert first == again
    assert MARKER.search(first.split("\n")[0])
    assert MARKER.search(first).group(1) != MARKER.search(
        feedback_comment(_student("4711", 8))).group(1)


def test_next_link_and_results_file(tmp_path: Any) -> None:
    assert canvas_api.next_link('<https://c.test/x?page=3>; rel="last"') is None
    assert canvas_api.next_link(None) is None
    (tmp_path / "results.json").write_text(json.dumps(_results(_student("1", 1))))
    assert canvas_api.read_results(tmp_path)["students"][0]["student"] == "1"
    with pytest.raises(UsageError, match="run `grader grade` first"):
        canvas_api.read_results(tmp_path / "nowhere")
    (tmp_path / "bad.json").write_text("{}")
    with pytest.raises(UsageError, match="no \"students\" list"):
        canvas_api.read_results(tmp_path / "bad.json")


def test_token_never_printed(canvas: tuple[FakeCanvas, str],
                             capsys: pytest.CaptureFixture[str]) -> None:
    state, url = canvas
    state.add("4711")
    state.bulk_status = 404
    results = _results(_student("4711", 7.5), _student("bob", 1, login_id="bob"))
    upload(results, api_url=url, course=COURSE, assignment=ASSIGNMENT, token=TOKEN,
           poll_interval=0)
    upload(results, api_url=url, course=COURSE, assignment=ASSIGNMENT, token=TOKEN,
           dry_run=True)
    with pytest.raises(UsageError) as info:
        upload(results, api_url=url, course=COURSE, assignment=ASSIGNMENT, token=TOKEN + "x")
    printed = capsys.readouterr()
    assert "4711" in printed.out and "bob (sis_login_id:bob)" in printed.out
    assert TOKEN not in printed.out + printed.err + str(info.value)
    assert all((s.auth or "").startswith("Bearer ") for s in state.seen)
    assert all(TOKEN not in json.dumps(s.query) + json.dumps(s.form) for s in state.seen)


def test_two_students_on_one_canvas_user(canvas: tuple[FakeCanvas, str]) -> None:
    state, url = canvas
    state.add("4711", sis="S1")
    results = _results(_student("4711", 7.5), _student("jane", 3, sis_id="S1"))
    report, _, _ = _run(url, results)
    assert [s.outcome for s in report.students] == ["posted", "failed"]
    assert "same Canvas user (4711)" in report.students[1].reason
    assert state.grades == {"4711": "7.5"}
