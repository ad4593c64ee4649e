"""2D transformations of named points in homogeneous coordinates, one step per operation.

``given``: ``points`` (name -> [x, y]) and ``operations``, a list applied in order, each
a mapping that names one operation (angles in degrees; ``about`` defaults to the origin):

* ``{translate: [tx, ty]}``: x' = x + tx, y' = y + ty.
* ``{rotate: θ, direction: ccw | cw, about: [xp, yp]}``: counter-clockwise unless ``cw``;
  about a pivot the matrix is T(p)·R(θ)·T(−p).
* ``{scale: [sx, sy], about: [xf, yf]}`` (or ``scale: s`` for both): T(f)·S·T(−f).
* ``{reflect: x | y | origin | y=x | y=-x}``, also written ``{reflect: {axis: x}}``;
  ``{reflect: {line: {m: 1, c: 2}}}`` about the line y = m·x + c, and
  ``{reflect: {line: {x: 3}}}`` about the vertical line x = 3.
* ``{shear: {x: shx, ref_y: yref}}``: x' = x + shx·(y − yref);
  ``{shear: {y: shy, ref_x: xref}}``: y' = y + shy·(x − xref) (references default to 0).
  Both ``x`` and ``y`` in one shear is the simultaneous x-y shear (each from the old
  coordinates); two shears one after the other are two operations.

``options``: ``convention: column`` (P' = M·P, the default) or ``row`` (P' = P·M, the
transpose, translation in the bottom row). Rows ``step, point, x, y`` (and the step's
``matrix`` on its first row); result: final ``points`` and the ``composite`` matrix.
Values are exact, with √2, √3 and √6 for angles that are multiples of 15°.

The question bank's Q10, two rotations of (6, 9):

>>> from reference.kind import solve
>>> t = solve(KIND, {"points": {"P": [6, 9]}, "operations": [{"rotate": 30}, {"rotate": 60}]})
>>> [(r["step"], str(r["x"]), str(r["y"])) for r in t.rows]
[(1, '3√3 - 9/2', '9√3/2 + 3'), (2, '-9', '6')]
>>> t.result["points"], t.result["composite"]
({'P': (-9, 6)}, ((0, -1, 0), (1, 0, 0), (0, 0, 1)))
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from reference.kind import SolverError
from reference.matrix import Matrix, scaling, translation
from reference.surd import divide, normalize, show
from reference.transform_common import (
    NUMBER_SCHEMA,
    Operation,
    about,
    angle_text,
    base_text,
    direction,
    make_kind,
    number,
    offset_text,
    operation_name,
    show_point,
    trig,
    vector,
    vector_schema,
)

AXES_2D = ("x", "y", "origin", "y=x", "y=-x")
MODIFIERS = {"direction": ("rotate",), "about": ("rotate", "scale")}

#: each reflection axis as the line a·x + b·y + c = 0 (the origin is a point reflection)
_AXIS_LINES: Mapping[str, tuple[int, int, int]] = {
    "x": (0, 1, 0), "y": (1, 0, 0), "y=x": (1, -1, 0), "y=-x": (1, 1, 0)}
_AXIS_TEXT: Mapping[str, tuple[str, str]] = {
    "x": ("the x-axis", "x' = x, y' = −y"),
    "y": ("the y-axis", "x' = −x, y' = y"),
    "origin": ("the origin", "x' = −x, y' = −y"),
    "y=x": ("the line y = x", "x' = y, y' = x"),
    "y=-x": ("the line y = −x", "x' = −y, y' = −x"),
}


# --- reading operations -----------------------------------------------------------------

def _translate(spec: Mapping[str, Any], where: str) -> Operation:
    """``{translate: [tx, ty]}``.

    >>> _translate({"translate": [2, 1]}, "op").text
    'translate by (2, 1)'
    """
    t = vector(spec["translate"], 2, f"{where}.translate")
    return Operation("translate", (t,), f"translate by {show_point(t)}",
                     "x' = x + tx, y' = y + ty")


def _pivot(spec: Mapping[str, Any], where: str) -> tuple[Any, ...]:
    """The ``about`` point of a rotation or scaling, the origin by default."""
    return vector(spec.get("about", [0, 0]), 2, f"{where}.about")


def _where(pivot: tuple[Any, ...]) -> str:
    """'about (1, 1)' or 'about the origin'."""
    return f"about {show_point(pivot)}" if any(pivot) else "about the origin"


def _rotate(spec: Mapping[str, Any], where: str) -> Operation:
    """``{rotate: θ, direction: ccw | cw, about: [xp, yp]}``.

    >>> _rotate({"rotate": 30, "about": [1, -1]}, "op").rule
    "x' = 1 + (x − 1)·cos θ − (y + 1)·sin θ, y' = -1 + (x − 1)·sin θ + (y + 1)·cos θ"
    """
    angle = number(spec["rotate"], f"{where}.rotate")
    turn, pivot = direction(spec, where), _pivot(spec, where)
    x, y = offset_text("x", pivot[0]), offset_text("y", pivot[1])
    bx, by = base_text(pivot[0]), base_text(pivot[1])
    if turn > 0:
        rule = f"x' = {bx}{x}·cos θ − {y}·sin θ, y' = {by}{x}·sin θ + {y}·cos θ"
    else:
        rule = f"x' = {bx}{x}·cos θ + {y}·sin θ, y' = {by}−{x}·sin θ + {y}·cos θ"
    text = f"rotate {angle_text(angle)} {'ccw' if turn > 0 else 'cw'} {_where(pivot)}"
    return Operation("rotate", (angle, turn, pivot), text, rule)


def _scale(spec: Mapping[str, Any], where: str) -> Operation:
    """``{scale: [sx, sy], about: [xf, yf]}``, or ``scale: s`` for both.

    >>> _scale({"scale": 2}, "op").args
    ((2, 2), (0, 0))
    """
    value = spec["scale"]
    if isinstance(value, (list, tuple)):
        factors = vector(value, 2, f"{where}.scale")
    else:
        factors = (number(value, f"{where}.scale"),) * 2
    pivot = _pivot(spec, where)
    rule = (f"x' = {base_text(pivot[0])}{offset_text('x', pivot[0])}·sx, "
            f"y' = {base_text(pivot[1])}{offset_text('y', pivot[1])}·sy")
    return Operation("scale", (factors, pivot),
                     f"scale by (sx, sy) = {show_point(factors)} {_where(pivot)}", rule)


def _axis_name(value: Any, where: str) -> str:
    """A reflection axis as written ('y = -x', 'Y'), in its canonical form.

    >>> _axis_name("y = −x", "op"), _axis_name("X", "op")
    ('y=-x', 'x')
    """
    text = str(value).replace(" ", "").replace("−", "-").lower()
    if text not in AXES_2D:
        raise SolverError(f"{where}: reflect about {value!r}? expected one of "
                          f"{', '.join(AXES_2D)}, or {{line: {{m: 1, c: 2}}}}")
    return text


def _line(value: Any, where: str) -> tuple[tuple[Any, Any, Any], str, str]:
    """A line {m, c} (y = m·x + c) or {x: k}: as a·x + b·y + c = 0, its text and rule.

    >>> _line({"m": 1, "c": 2}, "op")[:2], _line({"x": 3}, "op")[:2]
    (((1, -1, 2), 'the line y = x + 2'), ((1, 0, -3), 'the line x = 3'))
    """
    if not isinstance(value, Mapping) or not value:
        raise SolverError(f"{where}.line must be {{m: slope, c: intercept}} or {{x: k}}")
    unknown = set(value) - {"m", "c", "x"}
    if unknown or ("x" in value and set(value) != {"x"}) or ("x" not in value
                                                             and "m" not in value):
        raise SolverError(f"{where}.line must be {{m: slope, c: intercept}} (y = m·x + c) "
                          f"or {{x: k}} (a vertical line), not {dict(value)!r}")
    if "x" in value:
        k = number(value["x"], f"{where}.line.x")
        return (1, 0, -k), f"the line x = {show(k)}", f"x' = 2·{show(k)} − x, y' = y"
    m = number(value["m"], f"{where}.line.m")
    c = number(value.get("c", 0), f"{where}.line.c")
    slope = {1: "x", -1: "−x", 0: "0"}.get(m, f"{show(m)}·x")
    intercept = "" if not c else (f" + {show(c)}" if c > 0 else f" − {show(-c)}")
    text = f"the line y = {slope}{intercept}".replace("y = 0 + ", "y = ")
    yc = offset_text("y", c)
    rule = (f"x' = ((1 − m²)·x + 2m·{yc})/(1 + m²), "
            f"y' = {base_text(c)}(2m·x − (1 − m²)·{yc})/(1 + m²) with m = {show(m)}")
    return (m, -1, c), text, rule


def _reflect(spec: Mapping[str, Any], where: str) -> Operation:
    """``{reflect: axis}``, ``{reflect: {axis: ...}}`` or ``{reflect: {line: ...}}``.

    >>> _reflect({"reflect": {"axis": "y=x"}}, "op").args
    ('line', 1, -1, 0)
    """
    value = spec["reflect"]
    if isinstance(value, Mapping):
        if set(value) == {"axis"}:
            value = value["axis"]
        elif set(value) == {"line"}:
            line, text, rule = _line(value["line"], f"{where}.reflect")
            return Operation("reflect", ("line", *line), f"reflect about {text}", rule)
        else:
            raise SolverError(f"{where}.reflect must be an axis ({', '.join(AXES_2D)}), "
                              f"{{axis: ...}} or {{line: ...}}, not {dict(value)!r}")
    axis = _axis_name(value, f"{where}.reflect")
    text, rule = _AXIS_TEXT[axis]
    args = ("origin",) if axis == "origin" else ("line", *_AXIS_LINES[axis])
    return Operation("reflect", args, f"reflect about {text}", rule)


def _shear(spec: Mapping[str, Any], where: str) -> Operation:
    """``{shear: {x: shx, ref_y: yref}}``, ``{shear: {y: shy, ref_x: xref}}`` or both.

    >>> _shear({"shear": {"x": 0.5, "ref_y": -1}}, "op").text
    'shear x by 1/2 relative to y = -1'
    """
    value = spec["shear"]
    if not isinstance(value, Mapping) or not ({"x", "y"} & set(value)) \
            or set(value) - {"x", "y", "ref_x", "ref_y"}:
        raise SolverError(f"{where}.shear must be {{x: shx, ref_y: yref}} or "
                          f"{{y: shy, ref_x: xref}}, not {value!r}")
    for ref, axis in (("ref_y", "x"), ("ref_x", "y")):
        if ref in value and axis not in value:
            raise SolverError(f"{where}.shear: {ref} is the reference line of a shear "
                              f"in {axis}; give {axis}: too")
    shx = number(value.get("x", 0), f"{where}.shear.x")
    yref = number(value.get("ref_y", 0), f"{where}.shear.ref_y")
    shy = number(value.get("y", 0), f"{where}.shear.y")
    xref = number(value.get("ref_x", 0), f"{where}.shear.ref_x")
    parts, rules = [], []
    if "x" in value:
        parts.append(f"x by {show(shx)} relative to y = {show(yref)}")
        rules.append(f"x' = x + shx·{offset_text('y', yref)}")
    if "y" in value:
        parts.append(f"y by {show(shy)} relative to x = {show(xref)}")
        rules.append(f"y' = y + shy·{offset_text('x', xref)}")
    return Operation("shear", (shx, yref, shy, xref), "shear " + " and ".join(parts),
                     ", ".join(rules))


_PARSERS = {"translate": _translate, "rotate": _rotate, "scale": _scale,
            "reflect": _reflect, "shear": _shear}


def parse(spec: Mapping[str, Any], where: str) -> Operation:
    """One operation of the problem's list.

    >>> parse({"rotate": 90, "direction": "cw"}, "operations[0]").text
    'rotate 90° (cos θ = 0, sin θ = 1) cw about the origin'
    >>> parse({"reflect": {"line": {"m": 1, "c": 2}}}, "operations[0]").args
    ('line', 1, -1, 2)
    """
    return _PARSERS[operation_name(spec, where, MODIFIERS)](spec, where)


# --- matrices -----------------------------------------------------------------------------

def _rotation(args: tuple[Any, ...], variant: str) -> Matrix:
    """T(p)·R(±θ)·T(−p); ``sin_sign`` gives both sin θ terms the same sign.

    >>> _rotation((90, 1, (0, 0)), ""), _rotation((90, 1, (0, 0)), "sin_sign")[1]
    (((0, -1, 0), (1, 0, 0), (0, 0, 1)), (-1, 0, 0))
    """
    angle, turn, pivot = args
    if variant == "rotation_direction":
        turn = -turn
    c, s = trig(angle, variant)
    s = normalize(s * turn)
    lower = normalize(-s) if variant == "sin_sign" else s
    return about(((c, normalize(-s), 0), (lower, c, 0), (0, 0, 1)), pivot, variant)


def _scaling(args: tuple[Any, ...], variant: str) -> Matrix:
    """T(f)·S(sx, sy)·T(−f).

    >>> _scaling(((2, 3), (1, 1)), "")
    ((2, 0, -1), (0, 3, -2), (0, 0, 1))
    """
    factors, pivot = args
    return about(scaling(factors), pivot, variant)


def _translation(args: tuple[Any, ...], variant: str) -> Matrix:
    """T(tx, ty); ``translate_sign`` subtracts the offsets.

    >>> _translation(((2, 1),), "translate_sign")[0]
    (1, 0, -2)
    """
    (t,) = args
    return translation([-v for v in t] if variant == "translate_sign" else t)


def _reflection(args: tuple[Any, ...], variant: str) -> Matrix:
    """About the line a·x + b·y + c = 0: P' = P − 2(a·x + b·y + c)/(a² + b²)·(a, b).

    >>> _reflection(("line", 1, -1, 2), "")  # y = x + 2: x' = y − 2, y' = x + 2
    ((0, 1, -2), (1, 0, 2), (0, 0, 1))
    """
    if args[0] == "origin":
        return ((-1, 0, 0), (0, -1, 0), (0, 0, 1))
    _, a, b, c = args
    if variant == "line_through_origin":
        c = 0
    n = a * a + b * b
    return ((divide(b * b - a * a, n), divide(-2 * a * b, n), divide(-2 * a * c, n)),
            (divide(-2 * a * b, n), divide(a * a - b * b, n), divide(-2 * b * c, n)),
            (0, 0, 1))


def _shearing(args: tuple[Any, ...], variant: str) -> Matrix:
    """x' = x + shx·(y − yref), y' = y + shy·(x − xref), from the old coordinates.

    >>> _shearing((5, 0, 3, 0), "")
    ((1, 5, 0), (3, 1, 0), (0, 0, 1))
    """
    shx, yref, shy, xref = args
    if variant == "shear_no_ref":
        yref = xref = 0
    elif variant == "shear_ref_sign":
        yref, xref = -yref, -xref
    return ((1, shx, normalize(-shx * yref)), (shy, 1, normalize(-shy * xref)), (0, 0, 1))


_BUILDERS = {"translate": _translation, "rotate": _rotation, "scale": _scaling,
             "reflect": _reflection, "shear": _shearing}


def build(op: Operation, variant: str = "") -> Matrix:
    """An operation's matrix for column vectors (P' = M·P), under a variant of its rule.

    >>> build(parse({"rotate": 90, "about": [1, 1]}, "op"))
    ((0, -1, 2), (1, 0, 0), (0, 0, 1))
    >>> build(parse({"shear": {"x": 0.5, "ref_y": -1}}, "op"))
    ((1, Fraction(1, 2), Fraction(1, 2)), (0, 1, 0), (0, 0, 1))
    """
    return _BUILDERS[op.name](op.args, variant)


# --- the problem file's schema ------------------------------------------------------------

_REFLECT_SCHEMA = {"anyOf": [
    {"enum": list(AXES_2D)},
    {"type": "object", "additionalProperties": False, "minProperties": 1, "maxProperties": 1,
     "properties": {
         "axis": {"enum": list(AXES_2D)},
         "line": {"type": "object", "additionalProperties": False, "minProperties": 1,
                  "properties": {"m": NUMBER_SCHEMA, "c": NUMBER_SCHEMA, "x": NUMBER_SCHEMA}},
     }},
]}

OPERATION_SCHEMA = {
    "type": "object",
    "minProperties": 1,
    "additionalProperties": False,
    "properties": {
        "translate": vector_schema(2),
        "rotate": NUMBER_SCHEMA,
        "direction": {"enum": ["ccw", "cw"]},
        "about": vector_schema(2),
        "scale": {"anyOf": [NUMBER_SCHEMA, vector_schema(2)]},
        "reflect": _REFLECT_SCHEMA,
        "shear": {"type": "object", "additionalProperties": False, "minProperties": 1,
                  "properties": {"x": NUMBER_SCHEMA, "ref_y": NUMBER_SCHEMA,
                                 "y": NUMBER_SCHEMA, "ref_x": NUMBER_SCHEMA}},
    },
}

KIND = make_kind(name="transform_2d", title="2D transformations", dim=2,
                 operation_schema=OPERATION_SCHEMA, parse=parse, build=build,
                 doc=__doc__ or "")
