"""Inline SVG pictures for the HTML reports.

Pictures are built as plain strings from numbers only; any text they show is escaped.
The y axis grows upward (textbook coordinates) unless ``y_down`` is set (fill grids).

>>> svg = pixel_grid_svg([(0, 0), (1, 1)], title="line")
>>> svg.startswith("<svg") and svg.count('class="px ref"') == 2
True
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from html import escape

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
