"""Inline SVG pictures for the HTML reports.

Pictures are built as plain strings from numbers only; any text they show is escaped.
The y axis grows upward (textbook coordinates) unless ``y_down`` is set (fill grids).

>>> svg = pixel_grid_svg([(0, 0), (1, 1)], title="line")
>>> svg.startswith("<svg") and svg.count('class="px ref"') == 2
True
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from html import escape
from typing import Any

MAX_CELLS = 160  # a picture wider or taller than this many pixels is scaled to fit


def pixel_grid_svg(reference: Iterable[Sequence[int]],
                   student: Iterable[Sequence[int]] | None = None, *, title: str = "",
                   cell: int = 14, y_down: bool = False) -> str:
    """Pixels on a grid: the reference's, and where given the student's with the
    differences marked (missed pixels hollow, extra pixels crossed).

    Classes: ``ref`` reference only shown when no student set is given; ``both`` right,
    ``missed`` in the reference only, ``extra`` in the student's only.
    """
    ref = {(int(x), int(y)) for x, y in reference}
    stu = None if student is None else {(int(x), int(y)) for x, y in student}
    points = ref | (stu or set())
    if not points:
        return (f'<svg xmlns="http://www.w3.org/2000/svg" width="60" height="20" role="img">'
                f'<title>{escape(title)}</title>'
                '<text x="0" y="14" font-size="12">no pixels</text></svg>')
    xs = [p[0] for p in points]
    ys = [p[1] for p in points]
    x0, x1, y0, y1 = min(xs) - 1, max(xs) + 1, min(ys) - 1, max(ys) + 1
    span = max(x1 - x0 + 1, y1 - y0 + 1)
    if span > MAX_CELLS:
        cell = max(1, cell * MAX_CELLS // span)
    width, height = (x1 - x0 + 1) * cell, (y1 - y0 + 1) * cell
    margin = 28

    def sx(x: int) -> int:
        return margin + (x - x0) * cell

    def sy(y: int) -> int:
        return (y - y0) * cell if y_down else (y1 - y) * cell

    parts = [
        f'<svg xmlns="http://www.w3.org/2000/svg" class="pixels" role="img" '
        f'viewBox="0 0 {width + margin} {height + margin}" width="{width + margin}" '
        f'height="{height + margin}">',
        f"<title>{escape(title)}</title>",
        f'<rect x="{margin}" y="0" width="{width}" height="{height}" class="grid-bg"/>',
    ]
    if cell >= 6:
        for x in range(x0, x1 + 2):
            parts.append(f'<line x1="{sx(x)}" y1="0" x2="{sx(x)}" y2="{height}" class="grid"/>')
        for i in range(y1 - y0 + 2):
            parts.append(f'<line x1="{margin}" y1="{i * cell}" x2="{margin + width}" '
                         f'y2="{i * cell}" class="grid"/>')
    label_every = max(1, (span + 19) // 20)
    for x in range(x0, x1 + 1):
        if (x - x0) % label_every == 0:
            parts.append(f'<text x="{sx(x) + cell / 2:g}" y="{height + 14}" '
                         f'class="axis">{x}</text>')
    for y in range(y0, y1 + 1):
        if (y - y0) % label_every == 0:
            parts.append(f'<text x="{margin - 4}" y="{sy(y) + cell * 0.75:g}" class="axis" '
                         f'text-anchor="end">{y}</text>')
    for (x, y) in sorted(points):
        if stu is None:
            cls = "ref"
        elif (x, y) in ref and (x, y) in stu:
            cls = "both"
        elif (x, y) in ref:
            cls = "missed"
        else:
            cls = "extra"
        parts.append(f'<rect x="{sx(x) + 1}" y="{sy(y) + 1}" width="{max(cell - 2, 1)}" '
                     f'height="{max(cell - 2, 1)}" class="px {cls}"><title>({x}, {y}) {cls}'
                     f"</title></rect>")
        if cls == "extra" and cell >= 6:
            parts.append(f'<path d="M{sx(x) + 2} {sy(y) + 2} l{cell - 4} {cell - 4} '
                         f'M{sx(x) + cell - 2} {sy(y) + 2} l{4 - cell} {cell - 4}" class="cross"/>')
    parts.append("</svg>")
    return "".join(parts)


# --- shapes in the plane: polygons with a test ray, points before and after ------------

def _frame(points: Iterable[Sequence[float]], size: int = 320,
           pad: float = 0.12) -> tuple[Any, Any, int, int]:
    """Maps from plane coordinates (y up) to SVG coordinates, fitted to ``points``."""
    pts = [(float(x), float(y)) for x, y in points] or [(0.0, 0.0)]
    xs, ys = [p[0] for p in pts], [p[1] for p in pts]
    x0, x1, y0, y1 = min(xs), max(xs), min(ys), max(ys)
    span = max(x1 - x0, y1 - y0, 1e-9)
    x0, x1 = x0 - span * pad, x1 + span * pad
    y0, y1 = y0 - span * pad, y1 + span * pad
    scale = size / max(x1 - x0, y1 - y0)
    width, height = int((x1 - x0) * scale) + 1, int((y1 - y0) * scale) + 1

    def sx(x: float) -> float:
        return round((float(x) - x0) * scale, 2)

    def sy(y: float) -> float:
        return round((y1 - float(y)) * scale, 2)

    return sx, sy, width, height


def _svg_open(width: int, height: int, title: str, css: str) -> list[str]:
    return [f'<svg xmlns="http://www.w3.org/2000/svg" class="{css}" role="img" '
            f'viewBox="0 0 {width} {height}" width="{width}" height="{height}">',
            f"<title>{escape(title)}</title>",
            f'<rect x="0" y="0" width="{width}" height="{height}" class="plane-bg"/>']


def _meet_x(a: Sequence[float], b: Sequence[float], py: float) -> float | None:
    (xa, ya), (xb, yb) = (float(a[0]), float(a[1])), (float(b[0]), float(b[1]))
    if ya == yb:
        return None
    t = (py - ya) / (yb - ya)
    return xa + t * (xb - xa) if 0 <= t <= 1 else None


def polygon_svg(polygon: Sequence[Sequence[float]], point: Sequence[float],
                reference: Sequence[int], student: Sequence[int] | None = None, *,
                title: str = "") -> str:
    """The polygon, the test point and its ray towards +x, with each edge the reference
    counts marked where it meets the ray (a filled dot), and the student's counted edges
    (a ring: right where it surrounds a dot, ``extra`` where it stands alone).

    ``reference`` and ``student`` list edge numbers (from 1) counted as crossings.

    >>> svg = polygon_svg([(0, 0), (4, 0), (4, 4), (0, 4)], (2, 2), [2], [2, 4])
    >>> svg.count('class="crossing ref"'), svg.count('class="crossing mine extra"')
    (1, 1)
    """
    n = len(polygon)
    px, py = float(point[0]), float(point[1])
    right = max(float(x) for x, _ in polygon) + 1
    sx, sy, width, height = _frame([*polygon, point, (right, py)])
    parts = _svg_open(width, height, title, "plane polygon")
    path = " ".join(f"{sx(x)},{sy(y)}" for x, y in polygon)
    parts.append(f'<polygon points="{path}" class="shape"/>')
    parts.append(f'<line x1="{sx(px)}" y1="{sy(py)}" x2="{width}" y2="{sy(py)}" '
                 'class="ray"/>')
    for i in range(n):  # edge numbers, at each edge's middle
        (xa, ya), (xb, yb) = polygon[i], polygon[(i + 1) % n]
        mx, my = (float(xa) + float(xb)) / 2, (float(ya) + float(yb)) / 2
        parts.append(f'<text x="{sx(mx)}" y="{sy(my)}" class="label">{i + 1}</text>')
    ref = set(reference)
    for edge in sorted(ref):
        x = _meet_x(polygon[edge - 1], polygon[edge % n], py)
        if x is not None:
            parts.append(f'<circle cx="{sx(x)}" cy="{sy(py)}" r="4" class="crossing ref">'
                         f"<title>edge {edge} counted</title></circle>")
    for edge in sorted(set(student or ())):
        x = _meet_x(polygon[edge - 1], polygon[edge % n], py)
        if x is not None:
            cls = "mine" if edge in ref else "mine extra"
            parts.append(f'<circle cx="{sx(x)}" cy="{sy(py)}" r="7" class="crossing {cls}">'
                         f"<title>your edge {edge}</title></circle>")
    parts.append(f'<circle cx="{sx(px)}" cy="{sy(py)}" r="4" class="test-point">'
                 f"<title>the point ({escape(str(point[0]))}, {escape(str(point[1]))})"
                 "</title></circle>")
    parts.append("</svg>")
    return "".join(parts)


def shapes_svg(stages: Sequence[tuple[str, Mapping[str, Sequence[float]]]],
               student: Mapping[str, Sequence[float]] | None = None, *,
               title: str = "") -> str:
    """Named points joined in order, one outline per stage (the first is the shape as
    given, the last the reference's result), with the student's final points over the
    reference's. 3-D points are drawn by their x and y.

    >>> svg = shapes_svg([("given", {"A": (0, 0), "B": (1, 0)}),
    ...                   ("step 1", {"A": (2, 1), "B": (3, 1)})], {"A": (2, 1), "B": (3, 2)})
    >>> svg.count('class="stage'), svg.count('class="mine right"'), svg.count('class="mine wrong"')
    (2, 1, 1)
    """
    everything = [tuple(p[:2]) for _, pts in stages for p in pts.values()]
    everything += [tuple(p[:2]) for p in (student or {}).values() if len(p) >= 2]
    sx, sy, width, height = _frame(everything)
    parts = _svg_open(width, height, title, "plane shapes")
    last = len(stages) - 1
    for i, (name, pts) in enumerate(stages):
        cls = "given" if i == 0 else "final" if i == last else "middle"
        coords = [(float(p[0]), float(p[1])) for p in pts.values()]
        outline = " ".join(f"{sx(x)},{sy(y)}" for x, y in coords)
        tag = "polygon" if len(coords) > 2 else "polyline"
        parts.append(f'<{tag} points="{outline}" class="stage {cls}"><title>{escape(name)}'
                     f"</title></{tag}>")
        for x, y in coords:  # the points themselves: a lone point has no outline
            parts.append(f'<circle cx="{sx(x)}" cy="{sy(y)}" r="3" class="dot {cls}"/>')
        if i in (0, last):
            for label, (x, y) in zip(pts, coords):
                parts.append(f'<text x="{sx(x) + 4}" y="{sy(y) - 4}" class="label">'
                             f"{escape(str(label))}{'′' if i else ''}</text>")
    final = stages[-1][1] if stages else {}
    for label, p in sorted((student or {}).items()):
        if len(p) < 2:
            continue
        want = final.get(label)
        right = want is not None and all(abs(float(a) - float(b)) <= 0.01
                                         for a, b in zip(p, want))
        parts.append(f'<circle cx="{sx(p[0])}" cy="{sy(p[1])}" r="5" '
                     f'class="mine {"right" if right else "wrong"}"><title>your '
                     f"{escape(str(label))}′</title></circle>")
    parts.append("</svg>")
    return "".join(parts)
