"""``grader upload canvas``: post grades and one feedback comment per student through the
Canvas REST API (research note ``lms-formats.md`` §2.2).

What is sent, in order (one request at a time, which Canvas's leaky-bucket throttle favours):

1. ``GET /api/v1/courses/:course`` and ``GET .../assignments/:assignment``: the token, the
   course and the assignment are checked before anything is written (401 / 404 -> a one-line
   `UsageError`), and the assignment's ``points_possible`` decides the grade's form.
2. ``GET .../assignments/:assignment/submissions?include[]=submission_comments&include[]=user``
   (every page, following ``Link: <...>; rel="next"``): the course's students and the comments
   they already have. A student missing there is looked up once with
   ``GET .../submissions/:user_id?include[]=submission_comments`` (a 404 means not in the
   assignment: that student is reported, not posted).
3. ``POST .../submissions/update_grades`` with ``grade_data[<user_id>][posted_grade]`` and
   ``grade_data[<user_id>][text_comment]``, then ``GET /api/v1/progress/:id`` until the job is
   ``completed`` or ``failed`` (at most ``max_polls`` times). A ``failed`` job has still applied
   every grade but those of the users it names. When the bulk endpoint is not allowed (401,
   403 or 404 on it) each student gets ``PUT .../submissions/:user_id`` instead.

Canvas appends a new comment on every call that carries one, so each comment's first line
carries a marker ``[cg-grader #<hash>]`` (a hash of the comment) and a comment is sent only when
no existing comment of that student holds the same marker: re-running an upload re-posts the
grades (harmless) but never duplicates feedback.

Throttling: a 429, or a 403 whose body says "Rate Limit Exceeded", is retried after
``Retry-After`` seconds (else an exponential back-off), at most ``max_retries`` times; when
``X-Rate-Limit-Remaining`` runs low the next request waits for the bucket to drain.

The token goes only in the ``Authorization`` header, only to the ``--api-url`` host (redirects
are not followed, and a pagination link to another host is refused), and never into any
output or error message.
"""

from __future__ import annotations

import hashlib
import http.client
import ipaddress
import json
import re
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from email.message import Message
from email.utils import parsedate_to_datetime
from pathlib import Path
from typing import Any

from grader import __version__
from grader.errors import UsageError

#: A comment's marker: the text every later run looks for before posting the comment again.
MARKER = re.compile(r"\[cg-grader #([0-9a-f]{10})\]")
SIS_PREFIXES = ("sis_user_id:", "sis_login_id:", "sis_integration_id:", "lti_1_3_id:")
MAX_BODY = 16 * 2**20          # bytes read from one response at most
MAX_PAGES = 1000               # pages of one list at most
MAX_COMMENT = 4000             # characters of one feedback comment at most
LOW_WATER = 100.0              # X-Rate-Limit-Remaining below this: wait before the next request
LEAK_PER_SECOND = 10.0         # Canvas's default outflow (note §2.2)
MAX_WAIT = 120.0               # seconds waited for one Retry-After at most


# --- what happened ---------------------------------------------------------------------------

@dataclass
class StudentUpload:
    """What became of one student of ``results.json``."""

    student: str                     # the id in results.json
    user_id: str | None              # the Canvas user id posted to (None: not posted)
    grade: str | None                # the posted_grade sent (None: not sent)
    comment: str                     # the feedback comment (may be empty)
    outcome: str                     # posted | sent | skipped | failed | dry run
    reason: str = ""                 # why skipped or failed, or a note
    comment_sent: bool = False       # False when the same comment was already on Canvas

    @property
    def first_line(self) -> str:
        return self.comment.split("\n", 1)[0]


@dataclass
class UploadReport:
    """The outcome of `upload`: one `StudentUpload` per student of ``results.json``."""

    method: str                                      # bulk | per-student | dry run | nothing
    students: list[StudentUpload] = field(default_factory=list)
    progress: Mapping[str, Any] | None = None        # the bulk job's last Progress object
    warnings: list[str] = field(default_factory=list)

    def count(self, outcome: str) -> int:
        return sum(1 for s in self.students if s.outcome == outcome)

    def summary(self) -> str:
        """One line: how many students were posted, skipped and failed, and how."""
        parts = [f"{self.count(o)} {o}" for o in ("posted", "sent", "skipped", "failed",
                                                   "dry run") if self.count(o)]
        new = sum(1 for s in self.students if s.comment_sent)
        kept = sum(1 for s in self.students if s.outcome in ("posted", "sent")
                   and s.comment and not s.comment_sent)
        tail = "" if self.method == "dry run" else \
            f"; {new} new comment(s), {kept} already on Canvas"
        return f"canvas upload ({self.method}): " + (", ".join(parts) or "no students") + tail


# --- reading results.json --------------------------------------------------------------------

def read_results(path: str | Path) -> dict[str, Any]:
    """``results.json`` of a ``grader grade`` run: ``path`` is its folder or the file."""
    path = Path(path)
    file = path / "results.json" if path.is_dir() else path
    try:
        doc = json.loads(file.read_text(encoding="utf-8-sig"))
    except FileNotFoundError:
        raise UsageError("no results.json here (run `grader grade` first)",
                         source=str(path)) from None
    except OSError as exc:
        raise UsageError(f"cannot read results.json: {exc.strerror or exc}",
                         source=str(file)) from None
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise UsageError(f"results.json is not valid JSON: {exc}", source=str(file)) from None
    _check_results(doc, str(file))
    return doc


def _check_results(doc: Any, source: str = "results.json") -> None:
    if not isinstance(doc, dict) or not isinstance(doc.get("students"), list):
        raise UsageError("not a results.json of `grader grade` (no \"students\" list)",
                         source=source)
    for i, s in enumerate(doc["students"]):
        if not isinstance(s, dict) or not isinstance(s.get("student"), (str, int)):
            raise UsageError(f"students[{i}] has no \"student\" id", source=source)


# --- what to send ----------------------------------------------------------------------------

def grade_text(value: float) -> str:
    """A number as Canvas's ``posted_grade``: '.' decimal, at most 2 places, no separators.

    >>> grade_text(7.5), grade_text(10.0), grade_text(1/3), grade_text(-0.001)
    ('7.5', '10', '0.33', '0')
    """
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def canvas_user_id(student: Mapping[str, Any]) -> str | None:
    """The id a student of ``results.json`` has in Canvas's API: the student id when it is
    numeric (a Canvas user id, as Canvas's downloads name students) or already SIS-prefixed,
    else ``sis_user_id:<sis_id>`` or ``sis_login_id:<login_id>`` from the roster, else None."""
    sid = str(student.get("student", "")).strip()
    if sid.isascii() and sid.isdigit():
        return sid
    if sid.startswith(SIS_PREFIXES):
        return sid
    if student.get("sis_id"):
        return f"sis_user_id:{student['sis_id']}"
    if student.get("login_id"):
        return f"sis_login_id:{student['login_id']}"
    return None


def feedback_comment(student: Mapping[str, Any],
                     problems: Sequence[Mapping[str, Any]] = ()) -> str:
    """The feedback comment for one student: a first line with the totals per problem and the
    marker, then one line per problem (its score, the first mistake, the diagnoses)."""
    titles = {str(p.get("id")): str(p.get("title") or p.get("id")) for p in problems
              if isinstance(p, Mapping)}
    entries = student.get("problems") or {}
    if not isinstance(entries, Mapping):
        entries = {}
    shares, lines = [], []
    for pid, doc in entries.items():
        doc = doc if isinstance(doc, Mapping) else {}
        title = titles.get(str(pid), str(pid))
        if "score" in doc and "max_score" in doc:
            score = f"{grade_text(_float(doc['score']))}/{grade_text(_float(doc['max_score']))}"
            shares.append(f"{pid} {score}")
            line = f"{title}: {score}"
            mistake = doc.get("first_mistake")
            if isinstance(mistake, Mapping):
                where = f"row {mistake.get('row')}" if mistake.get("row") is not None else \
                    "a row"
                message = str(mistake.get("message") or mistake.get("status") or "")
                line += f"; first mistake at {where}" + (f": {message}" if message else "")
            codes = [str(d.get("code")) for d in doc.get("diagnoses") or []
                     if isinstance(d, Mapping) and d.get("code")]
            if codes:
                line += f"; diagnoses: {', '.join(codes)}"
        else:
            status = str(doc.get("status") or "not graded")
            shares.append(f"{pid} -")
            reason = str(doc.get("reason") or "")
            line = f"{title}: {status}" + (f" ({reason})" if reason and reason != status else "")
        lines.append(" ".join(line.split()))
    total = f"{grade_text(_float(student.get('total')))}/" \
            f"{grade_text(_float(student.get('max_total')))}"
    head = f"cg-grader: {total}" + (f" ({', '.join(shares)})" if shares else "")
    body = "\n".join(lines)
    digest = hashlib.sha256(f"{head}\n{body}".encode()).hexdigest()[:10]
    text = f"{head} [cg-grader #{digest}]" + (f"\n{body}" if body else "")
    if len(text) > MAX_COMMENT:
        text = text[:MAX_COMMENT - 40].rstrip() + "\n… (see the full report)"
    return text


def _float(value: Any) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return 0.0


@dataclass
class _Planned:
    entry: StudentUpload
    total: float = 0.0
    max_total: float = 0.0


def _plan(results: Mapping[str, Any], missing_as_zero: bool, comments: bool) -> list[_Planned]:
    problems = results.get("problems") or []
    planned = []
    for s in results["students"]:
        sid = str(s["student"])
        uid = canvas_user_id(s)
        status = str(s.get("status", ""))
        comment = feedback_comment(s, problems) if comments else ""
        entry = StudentUpload(sid, uid, None, comment, "pending")
        if uid is None:
            entry.outcome, entry.reason = "skipped", \
                "no Canvas user id (the id is not numeric and the roster gives no sis_id " \
                "or login_id)"
        elif status == "no submission" and not missing_as_zero:
            entry.outcome, entry.reason = "skipped", "no submission"
        total = 0.0 if status == "no submission" else _float(s.get("total"))
        planned.append(_Planned(entry, total, _float(s.get("max_total"))))
    return planned


def _grade_for(p: _Planned, points_possible: float | None) -> str:
    """Points when the assignment is out of the results' total (or its points are unknown),
    else a percentage, which Canvas scales to the assignment's points."""
    if points_possible is None or p.max_total <= 0 or abs(points_possible - p.max_total) < 5e-3:
        return grade_text(p.total)
    return grade_text(100 * p.total / p.max_total) + "%"


# --- HTTP ------------------------------------------------------------------------------------

@dataclass
class _Response:
    status: int
    headers: Message
    body: bytes
    url: str

    def json(self) -> Any:
        try:
            return json.loads(self.body.decode("utf-8"))
        except (UnicodeDecodeError, json.JSONDecodeError):
            return None

    def error_text(self) -> str:
        """The message Canvas gives in an error body, shortened."""
        doc = self.json()
        text = ""
        if isinstance(doc, dict):
            errors = doc.get("errors")
            if isinstance(errors, list):
                text = "; ".join(str(e.get("message", e)) if isinstance(e, dict) else str(e)
                                 for e in errors)
            elif isinstance(errors, dict):
                text = "; ".join(f"{k}: {v}" for k, v in errors.items())
            elif errors:
                text = str(errors)
            text = text or str(doc.get("error") or doc.get("message") or "")
        if not text and self.is_json_type():
            text = self.body.decode("utf-8", "replace")
        return " ".join(text.split())[:200]

    def is_json_type(self) -> bool:
        return "json" in (self.headers.get("Content-Type") or "").lower()


class _NoRedirect(urllib.request.HTTPRedirectHandler):
    """Redirects are not followed: a redirected request would carry the token elsewhere."""

    def redirect_request(self, req: Any, fp: Any, code: int, msg: str, headers: Any,
                         newurl: str) -> None:
        return None


def _is_loopback(host: str) -> bool:
    if host.lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def base_url(api_url: str) -> str:
    """The Canvas root from ``--api-url`` (``https://school.instructure.com``, with or without
    a trailing ``/api/v1``); a URL that cannot be a Canvas API is a `UsageError`."""
    text = (api_url or "").strip()
    parts = urllib.parse.urlsplit(text)
    if parts.scheme.lower() not in ("http", "https") or not parts.hostname:
        raise UsageError(f"--api-url must be the Canvas address, such as "
                         f"https://school.instructure.com (got {text[:80]!r})")
    if parts.username or parts.password:
        raise UsageError("--api-url must not carry a user name or password; the token comes "
                         "from the environment")
    if parts.query or parts.fragment:
        raise UsageError("--api-url must not have a query or a fragment")
    if parts.scheme.lower() == "http" and not _is_loopback(parts.hostname):
        raise UsageError(f"refusing to send the token over plain http to {parts.hostname}; "
                         f"use https://")
    path = re.sub(r"/api/v1/?$", "", parts.path.rstrip("/"))
    return urllib.parse.urlunsplit((parts.scheme.lower(), parts.netloc, path, "", ""))


def _path_id(value: Any, what: str) -> str:
    """A course, assignment or user id for a URL path: SIS ids percent-encoded (note §2.2)."""
    text = str(value).strip()
    if not text:
        raise UsageError(f"the {what} id is empty")
    for prefix in ("sis_course_id:", *SIS_PREFIXES):
        if text.startswith(prefix):
            rest = urllib.parse.quote(text[len(prefix):], safe="").replace(".", "%2E")
            return prefix + rest
    if not re.fullmatch(r"\d+", text):
        raise UsageError(f"the {what} id must be Canvas's number (as in its URLs) or "
                         f"sis_course_id:..., not {text[:40]!r}")
    return text


def next_link(header: str | None) -> str | None:
    """The ``rel="next"`` URL of a ``Link`` header, if any.

    >>> next_link('<https://c.test/a?page=2>; rel="next", <https://c.test/a?page=1>; rel="first"')
    'https://c.test/a?page=2'
    """
    if not header:
        return None
    for match in re.finditer(r"<([^>]*)>((?:\s*;\s*[^;,]*)*)", header):
        for param in match.group(2).split(";"):
            name, _, value = param.strip().partition("=")
            if name.strip().lower() == "rel" and "next" in value.strip().strip('"').split():
                return match.group(1).strip()
    return None


def _retry_after(headers: Message) -> float | None:
    raw = (headers.get("Retry-After") or "").strip()
    if not raw:
        return None
    try:
        return max(0.0, min(MAX_WAIT, float(raw)))
    except ValueError:
        pass
    try:
        when = parsedate_to_datetime(raw)
    except (TypeError, ValueError, IndexError):
        return None
    return max(0.0, min(MAX_WAIT, when.timestamp() - time.time()))


class _Client:
    """One Canvas host, one token; every request goes through `request`."""

    def __init__(self, base: str, token: str, *, sleep: Callable[[float], Any],
                 out: Callable[[str], Any], timeout: float, max_retries: int) -> None:
        self.base = base
        self.origin = urllib.parse.urlsplit(base)[:2]
        self.host = urllib.parse.urlsplit(base).netloc
        self.token = token
        self.sleep = sleep
        self.out = out
        self.timeout = timeout
        self.max_retries = max_retries
        proxies = urllib.request.ProxyHandler({} if _is_loopback(
            urllib.parse.urlsplit(base).hostname or "") else None)
        self.opener = urllib.request.build_opener(proxies, _NoRedirect)

    def redact(self, text: str) -> str:
        return text.replace(self.token, "***") if self.token else text

    def url(self, path: str, query: Sequence[tuple[str, str]] = ()) -> str:
        url = self.base + path
        return url + ("?" + urllib.parse.urlencode(list(query)) if query else "")

    def request(self, method: str, url: str, *, form: Sequence[tuple[str, str]] | None = None,
                what: str = "") -> _Response:
        """Send one request, waiting out throttling; 3xx is an error (never followed)."""
        if urllib.parse.urlsplit(url)[:2] != self.origin:
            raise UsageError(f"Canvas pointed {what or 'a request'} to another host "
                             f"({urllib.parse.urlsplit(url).netloc}); refusing to send the "
                             f"token there")
        data = urllib.parse.urlencode(list(form)).encode("ascii") if form is not None else None
        attempt = 0
        while True:
            response = self._send(method, url, data, what)
            if _rate_limited(response):
                if attempt >= self.max_retries:
                    raise UsageError(f"Canvas kept throttling this token ({response.status} "
                                     f"rate limit) after {attempt} retries; try again later")
                delay = _retry_after(response.headers)
                delay = min(MAX_WAIT, 2.0 ** attempt) if delay is None else delay
                self.out(f"canvas: rate limited on {what or method}; waiting {delay:g} s")
                self.sleep(delay)
                attempt += 1
                continue
            if response.status in (502, 503, 504) and method == "GET" and \
                    attempt < self.max_retries:
                self.sleep(min(MAX_WAIT, 2.0 ** attempt))
                attempt += 1
                continue
            if 300 <= response.status < 400:
                where = urllib.parse.urlsplit(response.headers.get("Location") or "").netloc
                raise UsageError(f"{self.host} answered {what or 'a request'} with a redirect"
                                 + (f" to {where}" if where else "")
                                 + "; give --api-url as the address Canvas is served from")
            self._pace(response)
            return response

    def _send(self, method: str, url: str, data: bytes | None, what: str) -> _Response:
        request = urllib.request.Request(url, data=data, method=method)
        request.add_header("Accept", "application/json")
        request.add_header("User-Agent", f"cg-grader/{__version__}")
        if data is not None:
            request.add_header("Content-Type", "application/x-www-form-urlencoded")
        request.add_unredirected_header("Authorization", f"Bearer {self.token}")
        try:
            with self.opener.open(request, timeout=self.timeout) as handle:
                body = handle.read(MAX_BODY + 1)
                status, headers = handle.status, handle.headers
        except urllib.error.HTTPError as exc:
            try:
                body = exc.read(MAX_BODY + 1)
            except (OSError, ValueError):
                body = b""
            status, headers = exc.code, exc.headers or Message()
            exc.close()
        except urllib.error.URLError as exc:
            reason = exc.reason
            text = reason.strerror if isinstance(reason, OSError) and reason.strerror else reason
            if isinstance(reason, TimeoutError):
                text = f"no answer within {self.timeout:g} s"
            raise UsageError(self.redact(f"cannot reach Canvas at {self.host}: {text}")) \
                from None
        except TimeoutError:
            raise UsageError(f"no answer from Canvas at {self.host} within {self.timeout:g} s"
                             f" ({what or method})") from None
        except (OSError, ValueError, http.client.HTTPException) as exc:
            raise UsageError(self.redact(f"the connection to Canvas at {self.host} failed "
                                         f"({what or method}): {exc}")) from None
        if len(body) > MAX_BODY:
            raise UsageError(f"Canvas at {self.host} sent more than {MAX_BODY // 2**20} MB for "
                             f"{what or method}")
        return _Response(status, headers, body, url)

    def _pace(self, response: _Response) -> None:
        """Wait for the throttle bucket to drain when Canvas says it is nearly full."""
        try:
            remaining = float(response.headers.get("X-Rate-Limit-Remaining") or "inf")
        except ValueError:
            return
        if remaining < LOW_WATER:
            self.sleep(min(10.0, (LOW_WATER - remaining) / LEAK_PER_SECOND))

    # -- typed helpers ---------------------------------------------------------------------

    def fail(self, response: _Response, what: str, not_found: str | None = None) -> UsageError:
        """The one-line error for a refused request (never with the token in it)."""
        return UsageError(self.redact(self._reason(response, what, not_found)))

    def _reason(self, response: _Response, what: str, not_found: str | None) -> str:
        detail = response.error_text()
        if response.status == 401:
            if "not authorized" in detail.lower() or detail.lower() == "unauthorized":
                return f"Canvas says the token's user may not {what} (401: {detail})"
            return (f"Canvas refused the token (401 {detail or 'Unauthorized'}): check the "
                    f"access token in the environment for {self.host}")
        if response.status == 404:
            if not response.is_json_type():
                return (f"{self.base} does not look like a Canvas API (404 without a Canvas "
                        f"error for {what})")
            return not_found or f"Canvas found nothing to {what} (404)"
        if response.status == 403:
            return f"Canvas forbids this token to {what} (403" + \
                (f": {detail})" if detail else ")")
        if response.status >= 500:
            return f"Canvas failed ({response.status}) to {what}; try again later"
        return f"Canvas refused to {what} ({response.status}" + \
            (f": {detail})" if detail else ")")

    def get_json(self, path: str, what: str, *, query: Sequence[tuple[str, str]] = (),
                 not_found: str | None = None) -> Any:
        response = self.request("GET", self.url(path, query), what=what)
        if response.status != 200:
            raise self.fail(response, what, not_found)
        doc = response.json()
        if doc is None:
            raise UsageError(f"{self.base} does not look like a Canvas API (no JSON for {what})")
        return doc

    def get_all(self, path: str, what: str, query: Sequence[tuple[str, str]]) -> list[Any]:
        """Every item of a paginated list, following ``rel="next"`` links."""
        url: str | None = self.url(path, query)
        items: list[Any] = []
        for _ in range(MAX_PAGES):
            if url is None:
                return items
            response = self.request("GET", url, what=what)
            if response.status != 200:
                raise self.fail(response, what)
            page = response.json()
            if not isinstance(page, list):
                raise UsageError(f"{self.base} does not look like a Canvas API (no list for "
                                 f"{what})")
            items.extend(page)
            url = next_link(response.headers.get("Link"))
        raise UsageError(f"Canvas gave more than {MAX_PAGES} pages for {what}")


def _rate_limited(response: _Response) -> bool:
    if response.status == 429:
        return True
    if response.status != 403:
        return False
    if b"rate limit exceeded" in response.body[:2000].lower():
        return True
    try:
        return float(response.headers.get("X-Rate-Limit-Remaining") or "1") <= 0
    except ValueError:
        return False


# --- the upload ------------------------------------------------------------------------------

def upload(results: Mapping[str, Any], *, api_url: str, course: str | int,
           assignment: str | int, token: str | None, dry_run: bool = False,
           out: Callable[[str], Any] = print, sleep: Callable[[float], Any] = time.sleep,
           missing_as_zero: bool = False, comments: bool = True, timeout: float = 30.0,
           max_retries: int = 5, poll_interval: float = 2.0, max_polls: int = 150,
           bulk: bool = True) -> UploadReport:
    """Post each student's total (and one feedback comment) of ``results`` (a
    ``results.json`` document) to one Canvas assignment; see the module's docstring.

    ``dry_run`` sends nothing at all (no request, no token needed) and prints one line per
    student. Students with status "no submission" are skipped unless ``missing_as_zero``.
    Progress lines and the final summary go to ``out``; waits go through ``sleep``.
    """
    _check_results(results)
    base = base_url(api_url)
    course_id = _path_id(course, "course")
    assignment_id = _path_id(assignment, "assignment")
    planned = _plan(results, missing_as_zero, comments)
    if dry_run:
        return _dry_run(planned, base, course_id, assignment_id, out)
    if not token or not token.strip():
        raise UsageError("no Canvas API token: put one in the environment (CANVAS_TOKEN, or the "
                         "variable named by --token-env)")
    client = _Client(base, token.strip(), sleep=sleep, out=out, timeout=timeout,
                     max_retries=max_retries)
    prefix = f"/api/v1/courses/{course_id}"
    client.get_json(prefix, "read the course",
                    not_found=f"Canvas has no course {course} visible to this token (404)")
    adoc = client.get_json(f"{prefix}/assignments/{assignment_id}", "read the assignment",
                           not_found=f"course {course} has no assignment {assignment} (404)")
    if not isinstance(adoc, dict) or "id" not in adoc:
        raise UsageError(f"{base} does not look like a Canvas API (no assignment object)")
    if adoc.get("published") is False:
        raise UsageError(f"assignment {assignment} is not published; Canvas takes grades only "
                         f"for published assignments")
    points = adoc.get("points_possible")
    points_possible = float(points) if isinstance(points, (int, float)) else None
    report = UploadReport("nothing")
    _resolve(client, planned, f"{prefix}/assignments/{assignment_id}/submissions", report)
    todo = [p for p in planned if p.entry.outcome == "pending"]
    for p in todo:
        p.entry.grade = _grade_for(p, points_possible)
    if points_possible is not None and any((p.entry.grade or "").endswith("%") for p in todo):
        report.warnings.append(f"the assignment is out of {grade_text(points_possible)} points, "
                               f"the results are not: posting percentages")
    report.students = [p.entry for p in planned]
    if todo:
        path = f"{prefix}/assignments/{assignment_id}/submissions"
        if not bulk or not _bulk(client, todo, path, report, poll_interval, max_polls):
            report.method = "per-student"
            _each(client, todo, path)
    for w in report.warnings:
        out(f"warning: {w}")
    for s in report.students:
        if s.outcome in ("skipped", "failed"):
            out(f"{s.student}: {s.outcome}: {s.reason}")
    out(report.summary())
    return report


def _dry_run(planned: list[_Planned], base: str, course: str, assignment: str,
             out: Callable[[str], Any]) -> UploadReport:
    out(f"dry run: nothing is sent to {urllib.parse.urlsplit(base).netloc} "
        f"(course {course}, assignment {assignment}); existing comments are not checked")
    for p in planned:
        e = p.entry
        if e.outcome == "skipped":
            out(f"{e.student}  skipped: {e.reason}")
            continue
        e.grade = grade_text(p.total)
        e.outcome = "dry run"
        comment = e.first_line if e.comment else "(no comment)"
        who = e.student if e.user_id == e.student else f"{e.student} ({e.user_id})"
        out(f"{who}  grade {e.grade} of {grade_text(p.max_total)}  {comment}")
    report = UploadReport("dry run", [p.entry for p in planned])
    out(report.summary())
    return report


def _has_marker(comment: str, existing: Sequence[Any]) -> bool:
    found = MARKER.search(comment)
    for c in existing:
        text = c.get("comment") if isinstance(c, Mapping) else None
        if not isinstance(text, str):
            continue
        if text.strip() == comment.strip() or (found and found.group(0) in text):
            return True
    return False


def _resolve(client: _Client, planned: list[_Planned], path: str,
             report: UploadReport) -> None:
    """Match each student to a submission of the assignment (its user id and comments)."""
    subs = client.get_all(path, "list the assignment's submissions",
                          [("include[]", "submission_comments"), ("include[]", "user"),
                           ("per_page", "100")])
    known: dict[str, Mapping[str, Any]] = {}
    for sub in subs:
        if not isinstance(sub, Mapping) or sub.get("user_id") is None:
            continue
        known[str(sub["user_id"])] = sub
        user = sub.get("user") if isinstance(sub.get("user"), Mapping) else {}
        for key, prefix in (("sis_user_id", "sis_user_id:"), ("login_id", "sis_login_id:"),
                            ("integration_id", "sis_integration_id:")):
            if user.get(key):
                known.setdefault(prefix + str(user[key]), sub)
    taken: dict[str, str] = {}
    for p in planned:
        e = p.entry
        if e.outcome != "pending" or e.user_id is None:
            continue
        sub = known.get(e.user_id)
        if sub is None:
            response = client.request(
                "GET", client.url(f"{path}/{_path_id(e.user_id, 'user')}",
                                  [("include[]", "submission_comments")]),
                what=f"read the submission of {e.student}")
            doc = response.json() if response.status == 200 else None
            if isinstance(doc, Mapping) and doc.get("user_id") is not None:
                sub = doc
            elif response.status in (200, 404):
                e.outcome, e.reason = "failed", \
                    f"no such student in this course or assignment in Canvas ({e.user_id})"
                continue
            elif response.status < 500:
                e.outcome = "failed"
                e.reason = client.fail(response, f"read the submission of {e.student}").message
                continue
            else:
                raise client.fail(response, f"read the submission of {e.student}")
        uid = str(sub["user_id"])
        if uid in taken:
            e.outcome, e.reason = "failed", \
                f"the same Canvas user ({uid}) as student {taken[uid]}; not posted twice"
            continue
        taken[uid] = e.student
        e.user_id = uid
        comments = sub.get("submission_comments") or []
        e.comment_sent = bool(e.comment) and not _has_marker(e.comment, comments)


def _bulk(client: _Client, todo: list[_Planned], path: str, report: UploadReport,
          poll_interval: float, max_polls: int) -> bool:
    """One ``update_grades`` call and its progress; False when bulk grading is not allowed."""
    form: list[tuple[str, str]] = []
    for p in todo:
        e = p.entry
        form.append((f"grade_data[{e.user_id}][posted_grade]", e.grade or ""))
        if e.comment_sent:
            form.append((f"grade_data[{e.user_id}][text_comment]", e.comment))
    what = "grade the submissions in bulk"
    response = client.request("POST", client.url(f"{path}/update_grades"), form=form, what=what)
    if response.status in (401, 403, 404):
        client.out(f"canvas: bulk grading not allowed ({response.status}); "
                   f"posting one student at a time")
        return False
    if response.status not in (200, 201):
        raise client.fail(response, what)
    progress = response.json()
    if not isinstance(progress, dict) or progress.get("id") is None:
        raise UsageError(f"{client.base} does not look like a Canvas API (no Progress object "
                         f"from update_grades)")
    report.method = "bulk"
    pid = urllib.parse.quote(str(progress["id"]), safe="")
    polls = 0
    while progress.get("workflow_state") not in ("completed", "failed") and polls < max_polls:
        client.sleep(poll_interval)
        polls += 1
        doc = client.get_json(f"/api/v1/progress/{pid}", "check the grading job")
        if isinstance(doc, dict):
            progress = doc
    report.progress = progress
    state = progress.get("workflow_state")
    if state == "completed":
        for p in todo:
            p.entry.outcome = "posted"
    elif state == "failed":
        message = str(progress.get("message") or "")
        named = re.search(r"find user.*?\bids?\b(.*)$", message, re.IGNORECASE | re.DOTALL)
        bad = set(re.findall(r"'([^']+)'", named.group(1))) if named else None
        for p in todo:
            e = p.entry
            if bad is None:
                e.outcome, e.reason = "failed", f"the Canvas grading job failed: {message[:200]}"
                e.comment_sent = False
            elif e.user_id in bad or e.student in bad:
                e.outcome, e.reason = "failed", "Canvas could not find this user"
                e.comment_sent = False
            else:
                e.outcome = "posted"
    else:
        report.warnings.append(f"the Canvas grading job (progress {progress.get('id')}) was "
                               f"still {state} after {polls} checks; look at the gradebook later")
        for p in todo:
            p.entry.outcome, p.entry.reason = "sent", "the grading job had not finished"
    return True


def _each(client: _Client, todo: list[_Planned], path: str) -> None:
    """``PUT .../submissions/:user_id`` per student (the fallback)."""
    done = 0
    for p in todo:
        e = p.entry
        form = [("submission[posted_grade]", e.grade or "")]
        if e.comment_sent:
            form.append(("comment[text_comment]", e.comment))
        what = f"grade {e.student}"
        try:
            response = client.request("PUT", client.url(f"{path}/{_path_id(e.user_id, 'user')}"),
                                      form=form, what=what)
        except UsageError as exc:
            raise UsageError(f"{exc.message} ({done} of {len(todo)} students were posted; "
                             f"re-running does not duplicate comments)") from None
        if response.status in (200, 201):
            e.outcome = "posted"
            done += 1
        else:
            e.outcome, e.reason = "failed", client.fail(response, what).message
            e.comment_sent = False


__all__ = ["MARKER", "StudentUpload", "UploadReport", "base_url", "canvas_user_id",
           "feedback_comment", "grade_text", "next_link", "read_results", "upload"]
