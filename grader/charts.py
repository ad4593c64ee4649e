"""Small SVG charts for the class summary, as strings.

Every chart is built from numbers only; every piece of text in it (titles, labels) is
escaped here, so the strings are safe to put in a page as they are. Sizes are fixed and
numbers are formatted deterministically, so the same data always gives the same bytes.
No scripts, no external resources; each chart is ``role="img"`` with an ``aria-label``
and a ``<title>`` tooltip on every bar and cell.
"""

from __future__ import annotations

from collections.abc import Sequence
from html import escape

#: the colour scale of the heatmap: white (no one wrong) to the report's red (everyone)
LOW = (255, 255, 255)
HIGH = (207, 34, 46)
NONE_FILL = "#eaeef2"


def num(value: float) -> str:
    """A coordinate as SVG text: at most 2 decimals, no trailing zeros, never ``-0``.

    >>> num(3), num(2.5), num(1 / 3), num(-0.001)
    ('3', '2.5', '0.33', '0')
    """
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def pct(share: float) -> str:
    """A share 0..1 as a whole percentage.

    >>> pct(0.5), pct(1), pct(1 / 3)
    ('50%', '100%', '33%')
    """
    return f"{int(share * 100 + 0.5)}%"


def colour(share: float) -> str:
    """The heatmap colour of a share 0..1, as ``#rrggbb``.

    >>> colour(0), colour(1), colour(0.5)
    ('#ffffff', '#cf222e', '#e79197')
    """
    share = min(1.0, max(0.0, share))
    rgb = (int(lo + (hi - lo) * share + 0.5) for lo, hi in zip(LOW, HIGH))
    return "#" + "".join(f"{c:02x}" for c in rgb)


def _text(x: float, y: float, text: str, cls: str, anchor: str = "middle") -> str:
    return (f'<text x="{num(x)}" y="{num(y)}" class="{cls}" text-anchor="{anchor}">'
            f"{escape(text)}</text>")


def histogram_svg(counts: Sequence[int], labels: Sequence[str], title: str) -> str:
    """A bar chart of ``counts``, one bar per label.

    >>> svg = histogram_svg([1, 0, 2], ["a", "b", "<c>"], "Scores & more")
    >>> svg.startswith('<svg') and 'aria-label="Scores &amp; more: a 1, b 0, &lt;c&gt; 2"' in svg
    True
    >>> svg.count('<rect class="bar"')
    3
    """
    if len(counts) != len(labels):
        raise ValueError("one label per count")
    width, height = 640, 260
    left, right, top, bottom = 40, 10, 28, 40
    plot_w, plot_h = width - left - right, height - top - bottom
    peak = max([*counts, 1])
    step = max(1, -(-peak // 5))                     # at most ~5 grid lines
    ceiling = step * -(-peak // step)
    slot = plot_w / max(1, len(counts))
    label = ", ".join(f"{lab} {n}" for lab, n in zip(labels, counts))
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" class="chart histogram" '
             f'viewBox="0 0 {width} {height}" width="{width}" height="{height}" role="img" '
             f'aria-label="{escape(title)}: {escape(label)}">',
             f"<title>{escape(title)}</title>",
             _text(width / 2, 16, title, "chart-title")]
    for tick in range(0, ceiling + 1, step):
        y = top + plot_h - plot_h * tick / ceiling
        parts.append(f'<line class="grid" x1="{left}" x2="{width - right}" y1="{num(y)}" '
                     f'y2="{num(y)}"/>')
        parts.append(_text(left - 6, y + 4, str(tick), "tick", "end"))
    for i, (n, lab) in enumerate(zip(counts, labels)):
        h = plot_h * n / ceiling
        x = left + i * slot
        noun = "student" if n == 1 else "students"
        parts.append(f'<rect class="bar" x="{num(x + 3)}" y="{num(top + plot_h - h)}" '
                     f'width="{num(slot - 6)}" height="{num(h)}">'
                     f"<title>{escape(lab)}: {n} {noun}</title></rect>")
        if n:
            parts.append(_text(x + slot / 2, top + plot_h - h - 4, str(n), "count"))
        parts.append(_text(x + slot / 2, top + plot_h + 16, lab, "tick"))
    parts.append(f'<line class="axis" x1="{left}" x2="{width - right}" '
                 f'y1="{top + plot_h}" y2="{top + plot_h}"/>')
    parts.append(_text(left + plot_w / 2, height - 6, "total score (% of the maximum)",
                       "axis-label"))
    parts.append("</svg>")
    return "".join(parts)


def heatmap_svg(matrix: Sequence[Sequence[float | None]], row_labels: Sequence[str],
                col_labels: Sequence[str], title: str) -> str:
    """A grid of shares 0..1 (None: not graded there), with a colour scale.

    >>> svg = heatmap_svg([[0.5, None]], ["k = 0"], ["p", "<y>"], "Q1")
    >>> svg.count('<rect class="cell'), "k = 0, &lt;y&gt;: not graded in this row" in svg
    (2, True)
    """
    if len(matrix) != len(row_labels) or any(len(r) != len(col_labels) for r in matrix):
        raise ValueError("the matrix must have one row per row label, one column per column")
    cell_w = max(56, 12 + 7 * max((len(c) for c in col_labels), default=0))
    cell_h = 22
    label_w = max(60, 8 + 7 * max((len(r) for r in row_labels), default=0))
    top, legend_h = 48, 44
    width = max(label_w + cell_w * len(col_labels) + 10, 420, 12 + 8 * len(title))
    height = top + cell_h * len(row_labels) + legend_h
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" class="chart heatmap" '
             f'viewBox="0 0 {width} {height}" width="{width}" height="{height}" role="img" '
             f'aria-label="{escape(title)}: share of students wrong, by row and field">',
             f"<title>{escape(title)}</title>",
             _text(4, 16, title, "chart-title", "start")]
    for j, name in enumerate(col_labels):
        parts.append(_text(label_w + cell_w * j + cell_w / 2, top - 8, name, "col-label"))
    for i, (row, label) in enumerate(zip(matrix, row_labels)):
        y = top + cell_h * i
        parts.append(_text(label_w - 6, y + cell_h / 2 + 4, label, "row-label", "end"))
        for j, share in enumerate(row):
            x = label_w + cell_w * j
            where = f"{label}, {col_labels[j]}"
            if share is None:
                parts.append(f'<rect class="cell none" x="{x}" y="{y}" width="{cell_w}" '
                             f'height="{cell_h}" fill="{NONE_FILL}">'
                             f"<title>{escape(where)}: not graded in this row</title></rect>")
                continue
            parts.append(f'<rect class="cell" x="{x}" y="{y}" width="{cell_w}" '
                         f'height="{cell_h}" fill="{colour(share)}">'
                         f"<title>{escape(where)}: {pct(share)} wrong</title></rect>")
            if share > 0:
                cls = "value dark" if share > 0.55 else "value"
                parts.append(_text(x + cell_w / 2, y + cell_h / 2 + 4, pct(share), cls))
    y = top + cell_h * len(row_labels) + 14
    parts.append(_text(4, y + 12, "wrong:", "legend", "start"))
    for k, share in enumerate((0, 0.25, 0.5, 0.75, 1)):
        x = 56 + 48 * k
        parts.append(f'<rect class="key" x="{x}" y="{y}" width="20" height="16" '
                     f'fill="{colour(share)}"/>')
        parts.append(_text(x + 23, y + 12, pct(share), "legend", "start"))
    if any(share is None for row in matrix for share in row):
        parts.append(f'<rect class="key" x="316" y="{y}" width="20" height="16" '
                     f'fill="{NONE_FILL}"/>')
        parts.append(_text(339, y + 12, "not graded", "legend", "start"))
    parts.append("</svg>")
    return "".join(parts)


__all__ = ["colour", "heatmap_svg", "histogram_svg", "num", "pct"]
