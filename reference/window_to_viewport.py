"""Window-to-viewport mapping: world points in a window to device points in a viewport.

``given``: ``window`` and ``viewport`` ({xmin, ymin, xmax, ymax}) and ``points``
(name -> [xw, yw]). Setup: the scale factors

    sx = (xvmax − xvmin)/(xwmax − xwmin),   sy = (yvmax − yvmin)/(ywmax − ywmin);

then one row per point, in the given order: xv = xvmin + (xw − xwmin)·sx,
yv = yvmin + (yw − ywmin)·sy. The result is every point's (xv, yv) and the composite
T(xvmin, yvmin)·S(sx, sy)·T(−xwmin, −ywmin) for column vectors; ``convention: row`` writes
it as the bank's workstation transformation VT = T·S·T1 with translations in the bottom
row (the transpose). A point outside the window is allowed: it maps outside the viewport
(clipping is a separate step). A window or viewport with no width or no height is refused;
xmax < xmin is allowed and flips that axis (a device whose y grows downwards).

Rows are computed from the setup's sx and sy, so a student's own (wrong) sx carries.

>>> from reference.kind import solve
>>> t = solve(KIND, {"window": {"xmin": 20, "ymin": 40, "xmax": 80, "ymax": 80},
...                  "viewport": {"xmin": 30, "ymin": 40, "xmax": 60, "ymax": 70},
...                  "points": {"P": [30, 80]}})
>>> t.setup, t.rows[0]
({'sx': Fraction(1, 2), 'sy': Fraction(3, 4)}, {'point': 'P', 'xv': 35, 'yv': 70})
>>> t.result["composite"]
((Fraction(1, 2), 0, 20), (0, Fraction(3, 4), 10), (0, 0, 1))
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

from reference.kind import Column, Field, Kind, Mutant, Row, SolverError, choice
from reference.matrix import Matrix, product, scaling, translation, transpose
from reference.surd import Number, divide, normalize, show
from reference.transform_common import (
    CONVENTIONS,
    NUMBER_SCHEMA,
    Coords,
    name_index,
    number,
    points_schema,
    read_points,
)

EDGES = ("xmin", "ymin", "xmax", "ymax")
#: the examples' problem (Unit 3 Q3's numbers)
_EXAMPLE: Mapping[str, Any] = {
    "window": {"xmin": 20, "ymin": 40, "xmax": 80, "ymax": 80},
    "viewport": {"xmin": 30, "ymin": 40, "xmax": 60, "ymax": 70},
    "points": {"P": [30, 80], "Q": [50, 60], "R": [80, 40]},
}


@dataclass(frozen=True)
class Params:
    window: tuple[Number, Number, Number, Number]     # xmin, ymin, xmax, ymax
    viewport: tuple[Number, Number, Number, Number]
    names: tuple[str, ...]
    points: tuple[Coords, ...]
    sx: Number
    sy: Number
    convention: str
    #: xv = xvmin + (xw − xwmin)·sx; False is the mistake that forgets − xwmin
    from_window_min: bool = True

    @property
    def composite(self) -> Matrix:
        """T(xvmin, yvmin)·S(sx, sy)·T(−xwmin, −ywmin), for column vectors.

        >>> prepare(_EXAMPLE, {}).composite
        ((Fraction(1, 2), 0, 20), (0, Fraction(3, 4), 10), (0, 0, 1))
        """
        steps = [translation(self.viewport[:2]), scaling((self.sx, self.sy))]
        if self.from_window_min:
            steps.append(translation([-v for v in self.window[:2]]))
        return product(steps, 3)


@dataclass(frozen=True)
class State:
    params: Params
    index: int
    sx: Number     # the scale factors this row is computed with (the student's own)
    sy: Number
    xv: Number
    yv: Number


def _rectangle(given: Mapping[str, Any], name: str) -> tuple[Number, ...]:
    """(xmin, ymin, xmax, ymax) of the window or viewport; one with no width or no
    height is refused.

    >>> _rectangle({"window": {"xmin": 0, "ymin": 0, "xmax": 0.5, "ymax": 2}}, "window")
    (0, 0, Fraction(1, 2), 2)
    """
    rect = given.get(name)
    if not isinstance(rect, Mapping) or set(rect) != set(EDGES):
        raise SolverError(f"{name} must be {{xmin: .., ymin: .., xmax: .., ymax: ..}}, "
                          f"not {rect!r}")
    xmin, ymin, xmax, ymax = (number(rect[e], f"{name}.{e}") for e in EDGES)
    for axis, low, high in (("x", xmin, xmax), ("y", ymin, ymax)):
        if low == high:
            size = "width" if axis == "x" else "height"
            why = (f"s{axis} would divide by zero" if name == "window"
                   else "every point would map onto one line")
            raise SolverError(f"the {name} has no {size} ({axis}min = {axis}max = "
                              f"{show(low)}): {why}")
    return xmin, ymin, xmax, ymax


def prepare(given: Mapping[str, Any], options: Mapping[str, Any]) -> Params:
    """The rectangles, the points and the scale factors.

    >>> p = prepare({"window": {"xmin": 0, "ymin": 0, "xmax": 10, "ymax": 10},
    ...              "viewport": {"xmin": 0, "ymin": 0, "xmax": 5, "ymax": 20},
    ...              "points": {"A": [1, 1]}}, {})
    >>> p.sx, p.sy
    (Fraction(1, 2), 2)
    """
    if not isinstance(given, Mapping):
        raise SolverError("given must be a mapping with window, viewport and points")
    window, viewport = _rectangle(given, "window"), _rectangle(given, "viewport")
    names, points = read_points(given, 2)
    sx = divide(viewport[2] - viewport[0], window[2] - window[0])
    sy = divide(viewport[3] - viewport[1], window[3] - window[1])
    return Params(window, viewport, names, points, sx, sy,
                  choice(options, "convention", CONVENTIONS))


def setup(p: Params, rows: Sequence[Mapping[str, Any]] = ()) -> Row:
    """sx and sy, which a student writes above the table."""
    return {"sx": p.sx, "sy": p.sy}


def _map(p: Params, index: int, sx: Number, sy: Number) -> State:
    """The viewport point of point ``index`` with the scale factors (sx, sy).

    >>> p = prepare(_EXAMPLE, {})
    >>> _map(p, 0, 2, 2).xv, _map(replace(p, from_window_min=False), 0, 2, 2).xv
    (50, 90)
    """
    xw, yw = p.points[index]
    dx, dy = (xw - p.window[0], yw - p.window[1]) if p.from_window_min else (xw, yw)
    return State(p, index, sx, sy, normalize(p.viewport[0] + dx * sx),
                 normalize(p.viewport[1] + dy * sy))


def first(p: Params, setup: Mapping[str, Any] | None = None) -> State | None:
    """Row 0, from the student's own sx and sy when ``setup`` gives them.

    >>> p = prepare(_EXAMPLE, {})
    >>> row(first(p)), row(first(p, {"sx": 1}))
    ({'point': 'P', 'xv': 35, 'yv': 70}, {'point': 'P', 'xv': 40, 'yv': 70})
    """
    if not p.names:
        return None
    given = setup or {}
    sx = normalize(given["sx"]) if given.get("sx") is not None else p.sx
    sy = normalize(given["sy"]) if given.get("sy") is not None else p.sy
    return _map(p, 0, sx, sy)


def step(s: State) -> State | None:
    """The next point, with this row's scale factors (the student's own, carried).

    >>> p = prepare(_EXAMPLE, {})
    >>> row(step(first(p, {"sx": 1}))), step(step(step(first(p))))
    ({'point': 'Q', 'xv': 60, 'yv': 55}, None)
    """
    if s.index + 1 >= len(s.params.names):
        return None
    return _map(s.params, s.index + 1, s.sx, s.sy)


def from_row(p: Params, values: Mapping[str, Any], like: State | None = None) -> State:
    """A row's state: its point and (xv, yv); the scale factors come from ``like``.

    >>> p = prepare(_EXAMPLE, {})
    >>> from_row(p, {"point": "q'", "xv": 1, "yv": 2}).index
    1
    """
    if values.get("point") is not None:
        index = name_index(p.names, values["point"])
    elif like is not None:
        index = like.index
    else:
        raise KeyError("point")
    sx, sy = (like.sx, like.sy) if like is not None else (p.sx, p.sy)
    return State(p, index, sx, sy, normalize(values["xv"]), normalize(values["yv"]))


def row(s: State) -> Row:
    """point, xv, yv (see `first`)."""
    return {"point": s.params.names[s.index], "xv": s.xv, "yv": s.yv}


def shown(p: Params, m: Matrix) -> Matrix:
    """A column-vector matrix in the problem's convention (the transpose for row vectors).

    >>> shown(prepare(_EXAMPLE, {"convention": "row"}), ((1, 2), (3, 4)))
    ((1, 3), (2, 4))
    """
    return m if p.convention == "column" else transpose(m)


def result(p: Params, rows: Sequence[Mapping[str, Any]]) -> Row:
    """Each point's (xv, yv) from the rows, and the problem's composite.

    >>> result(prepare(_EXAMPLE, {}), [{"point": "P", "xv": 35, "yv": 70}])["points"]
    {'P': (35, 70)}
    """
    points: dict[str, tuple[Number, Number]] = {}
    for r in rows:
        try:
            name = p.names[name_index(p.names, r.get("point"))]
            points[name] = (normalize(r.get("xv")), normalize(r.get("yv")))
        except (TypeError, ValueError):
            continue
    ordered = {name: points[name] for name in p.names if name in points}
    return {"points": ordered, "composite": shown(p, p.composite)}


def estimate(p: Params) -> int:
    """One row per point."""
    return len(p.names)


def _outside(p: Params, xw: Any, yw: Any) -> bool:
    """Is (xw, yw) outside the window (allowed: it maps outside the viewport)?

    >>> _outside(prepare(_EXAMPLE, {}), 90, 50), _outside(prepare(_EXAMPLE, {}), 20, 40)
    (True, False)
    """
    (x0, y0, x1, y1) = p.window
    return not (min(x0, x1) <= xw <= max(x0, x1) and min(y0, y1) <= yw <= max(y0, y1))


def explain(before: State | None, after: State) -> str:
    """The mapping formulas with this point's numbers.

    >>> explain(None, first(prepare(_EXAMPLE, {})))[:57]
    'P: xv = xvmin + (xw − xwmin)·sx = 30 + (30 − 20)·1/2 = 35'
    """
    p = after.params
    xw, yw = p.points[after.index]
    name = p.names[after.index]
    text = (f"{name}: xv = xvmin + (xw − xwmin)·sx = {show(p.viewport[0])} + ({show(xw)} − "
            f"{show(p.window[0])})·{show(after.sx)} = {show(after.xv)}, yv = yvmin + "
            f"(yw − ywmin)·sy = {show(p.viewport[1])} + ({show(yw)} − {show(p.window[1])})·"
            f"{show(after.sy)} = {show(after.yv)}")
    if _outside(p, xw, yw):
        text += f" ({name} is outside the window, so it maps outside the viewport)"
    return text


def _inverted(p: Params) -> Params | None:
    """The mistake sx = window/viewport: None when that changes nothing (|sx| = |sy| = 1).

    >>> _inverted(prepare(_EXAMPLE, {})).sx
    2
    """
    sx, sy = divide(1, p.sx), divide(1, p.sy)
    return None if (sx, sy) == (p.sx, p.sy) else replace(p, sx=sx, sy=sy)


RECT_SCHEMA = {
    "type": "object",
    "required": list(EDGES),
    "additionalProperties": False,
    "properties": {e: NUMBER_SCHEMA for e in EDGES},
}

KIND = Kind(
    name="window_to_viewport",
    title="Window to viewport",
    given_schema={
        "type": "object",
        "required": ["window", "viewport", "points"],
        "additionalProperties": False,
        "properties": {"window": RECT_SCHEMA, "viewport": RECT_SCHEMA,
                       "points": points_schema(2)},
    },
    options_schema={
        "type": "object",
        "additionalProperties": False,
        "properties": {"convention": {"enum": list(CONVENTIONS)}},
    },
    setup_fields=(
        Field("sx", "sx", aliases=("s_x", "scale x", "scaling factor x", "x scale"),
              doc="sx = (xvmax − xvmin)/(xwmax − xwmin)"),
        Field("sy", "sy", aliases=("s_y", "scale y", "scaling factor y", "y scale"),
              doc="sy = (yvmax − yvmin)/(ywmax − ywmin)"),
    ),
    step_fields=(
        Field("point", "point", weight=0, type="text",
              aliases=("vertex", "name", "label", "point name")),
        Field("xv", "xv", aliases=("x_v", "xv'", "viewport x", "x viewport", "x'")),
        Field("yv", "yv", aliases=("y_v", "yv'", "viewport y", "y viewport", "y'")),
    ),
    result_fields=(
        Field("points", "points", type="points",
              aliases=("viewport points", "final points", "mapped points")),
        Field("composite", "composite matrix", type="matrix",
              aliases=("composite matrix", "vt", "viewing transformation", "workstation "
                       "transformation")),
    ),
    columns=(Column("point", ("point",)), Column("(xv, yv)", ("xv", "yv"))),
    mutants=(
        Mutant("inverted_scale",
               "sx = (xvmax − xvmin)/(xwmax − xwmin): the viewport's size over the window's "
               "(likewise sy), not the window's over the viewport's.", params=_inverted),
        Mutant("missing_term",
               "xv = xvmin + (xw − xwmin)·sx: subtract xwmin before scaling (likewise "
               "yv = yvmin + (yw − ywmin)·sy).",
               params=lambda p: replace(p, from_window_min=False) if any(p.window[:2])
               else None),
        Mutant("swapped_axes",
               "sx comes from the x extents and sy from the y extents: sx = (xvmax − xvmin)/"
               "(xwmax − xwmin), sy = (yvmax − yvmin)/(ywmax − ywmin).",
               params=lambda p: replace(p, sx=p.sy, sy=p.sx) if p.sx != p.sy else None),
    ),
    explain=explain,
    prepare=prepare, setup=setup, first=first, step=step, from_row=from_row, row=row,
    result=result, estimate=estimate,
    point=("xv", "yv"),
    doc=__doc__ or "",
)
