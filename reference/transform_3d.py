"""3D transformations of named points in homogeneous coordinates (4×4), one step per
operation.

``given``: ``points`` (name -> [x, y, z]) and ``operations``, applied in order (angles in
degrees, counter-clockwise unless ``direction: cw``):

* ``{translate: [tx, ty, tz]}``.
* ``{rotate: θ, axis: x | y | z}``, optionally ``about: [x, y, z]``, a point the axis
  passes through (the axis is then parallel to x, y or z). Counter-clockwise looking from
  the positive end of the axis towards the origin (the right-hand rule): Rz takes x
  towards y, Rx takes y towards z, Ry takes z towards x.
* ``{rotate: θ, axis: {through: [[x1, y1, z1], [x2, y2, z2]]}}``: about the axis through
  the two points, directed from the first to the second; counter-clockwise looking from
  the second point towards the first (the right-hand rule about u = p2 − p1), so
  ``through: [[0, 0, 0], [0, 0, 1]]`` is ``axis: z``. The matrix is
  T(p1)·R(u, θ)·T(−p1) with Rodrigues' R = cos θ·I + sin θ·[u]× + (1 − cos θ)·u·uᵀ for the
  unit vector u; it stays exact when |p2 − p1|² is a square times 1, 2, 3 or 6.
* ``{scale: [sx, sy, sz], about: [x, y, z]}`` (or ``scale: s`` for all three).
* ``{reflect: xy | yz | xz}``, also ``{reflect: {plane: xy}}``: through that plane
  (xy negates z, yz negates x, xz negates y).
* ``{shear: {z: [shx, shy], ref: zref}}``: relative to z, x' = x + shx·(z − zref),
  y' = y + shy·(z − zref), z unchanged; ``{shear: {x: [shy, shz]}}`` changes y and z in
  proportion to x, ``{shear: {y: [shx, shz]}}`` changes x and z (``ref`` defaults to 0).

``options``: ``convention: column`` (default) or ``row``. Rows ``step, point, x, y, z``.

The question bank's Q16, (5, 5, 5) rotated 90° about z:

>>> from reference.kind import solve
>>> t = solve(KIND, {"points": {"P": [5, 5, 5]}, "operations": [{"rotate": 90, "axis": "z"}]})
>>> t.result["points"]
{'P': (-5, 5, 5)}
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from reference.kind import SolverError
from reference.matrix import Matrix, identity, scaling, translation
from reference.surd import divide, normalize, show, sqrt
from reference.transform_common import (
    AXES,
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

MODIFIERS = {"direction": ("rotate",), "axis": ("rotate",), "about": ("rotate", "scale")}
PLANES = ("xy", "yz", "xz")
_UNIT = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}
#: the plane each axis rotates, as (from, towards) for a counter-clockwise turn
_TURNS = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}
_SHEARED = {"x": (1, 2), "y": (0, 2), "z": (0, 1)}


# --- reading operations -----------------------------------------------------------------

def _translate(spec: Mapping[str, Any], where: str) -> Operation:
    """``{translate: [tx, ty, tz]}``.

    >>> _translate({"translate": [10, 20, 5]}, "op").args
    ((10, 20, 5),)
    """
    t = vector(spec["translate"], 3, f"{where}.translate")
    return Operation("translate", (t,), f"translate by {show_point(t)}",
                     "x' = x + tx, y' = y + ty, z' = z + tz")


def _axis_rule(label: str, turn: int, point: tuple[Any, ...]) -> str:
    """Rz: x' = x·cos θ − y·sin θ, y' = x·sin θ + y·cos θ, z' = z (and cyclically).

    >>> _axis_rule("y", -1, (0, 0, 0))
    "z' = z·cos θ + x·sin θ, x' = −z·sin θ + x·cos θ, y' = y"
    """
    i, j = _TURNS[label]
    a, b = AXES[i], AXES[j]
    da, db = offset_text(a, point[i]), offset_text(b, point[j])
    ba, bb = base_text(point[i]), base_text(point[j])
    fixed = AXES[3 - i - j]
    if turn > 0:
        return (f"{a}' = {ba}{da}·cos θ − {db}·sin θ, {b}' = {bb}{da}·sin θ + {db}·cos θ, "
                f"{fixed}' = {fixed}")
    return (f"{a}' = {ba}{da}·cos θ + {db}·sin θ, {b}' = {bb}−{da}·sin θ + {db}·cos θ, "
            f"{fixed}' = {fixed}")


def _rotate(spec: Mapping[str, Any], where: str) -> Operation:
    """``{rotate: θ, axis: x | y | z, about: [...]}`` or ``axis: {through: [p1, p2]}``.

    >>> _rotate({"rotate": 30, "axis": {"through": [[0, 0, 0], [0, 0, 2]]}}, "op").args[3]
    (0, 0, 2)
    """
    angle = number(spec["rotate"], f"{where}.rotate")
    turn = direction(spec, where)
    axis = spec.get("axis")
    head = f"rotate {angle_text(angle)} {'ccw' if turn > 0 else 'cw'}"
    if isinstance(axis, str) and axis.lower() in _UNIT:
        label = axis.lower()
        point = vector(spec.get("about", [0, 0, 0]), 3, f"{where}.about")
        where_text = (f"about the axis parallel to {label} through {show_point(point)}"
                      if any(point) else f"about the {label}-axis")
        return Operation("rotate", (angle, turn, point, _UNIT[label], label),
                         f"{head} {where_text}", _axis_rule(label, turn, point))
    if isinstance(axis, Mapping) and set(axis) == {"through"}:
        if "about" in spec:
            raise SolverError(f"{where}: an axis through two points needs no 'about'")
        ends = axis["through"]
        if not isinstance(ends, (list, tuple)) or len(ends) != 2:
            raise SolverError(f"{where}.axis.through must be two points [[x1, y1, z1], "
                              f"[x2, y2, z2]], not {ends!r}")
        p1 = vector(ends[0], 3, f"{where}.axis.through[0]")
        p2 = vector(ends[1], 3, f"{where}.axis.through[1]")
        v = tuple(normalize(b - a) for a, b in zip(p1, p2))
        if not any(v):
            raise SolverError(f"{where}.axis.through: the two points are the same, so they "
                              "give no axis")
        rule = ("T(p1)·R·T(−p1) with R = cos θ·I + sin θ·[u]× + (1 − cos θ)·u·uᵀ, "
                f"u = {show_point(v)}/|{show_point(v)}|, counter-clockwise looking from "
                "p2 towards p1")
        return Operation("rotate", (angle, turn, p1, v, None),
                         f"{head} about the axis through {show_point(p1)} and "
                         f"{show_point(p2)}", rule)
    raise SolverError(f"{where}: a 3D rotation needs an axis: x, y, z or "
                      f"{{through: [[x1, y1, z1], [x2, y2, z2]]}}, not {axis!r}")


def _scale(spec: Mapping[str, Any], where: str) -> Operation:
    """``{scale: [sx, sy, sz], about: [...]}``, or ``scale: s`` for all three.

    >>> _scale({"scale": [3, 2, 4]}, "op").text
    'scale by (sx, sy, sz) = (3, 2, 4) about the origin'
    """
    value = spec["scale"]
    if isinstance(value, (list, tuple)):
        factors = vector(value, 3, f"{where}.scale")
    else:
        factors = (number(value, f"{where}.scale"),) * 3
    pivot = vector(spec.get("about", [0, 0, 0]), 3, f"{where}.about")
    rule = ", ".join(f"{a}' = {base_text(c)}{offset_text(a, c)}·s{a}"
                     for a, c in zip(AXES, pivot))
    where_text = f"about {show_point(pivot)}" if any(pivot) else "about the origin"
    return Operation("scale", (factors, pivot),
                     f"scale by (sx, sy, sz) = {show_point(factors)} {where_text}", rule)


def _reflect(spec: Mapping[str, Any], where: str) -> Operation:
    """``{reflect: xy | yz | xz}`` or ``{reflect: {plane: ...}}``.

    >>> _reflect({"reflect": {"plane": "yz"}}, "op").rule
    "x' = −x, y' = y, z' = z"
    """
    value = spec["reflect"]
    if isinstance(value, Mapping) and set(value) == {"plane"}:
        value = value["plane"]
    plane = "".join(sorted(str(value).lower().replace(" ", "")))
    if plane not in PLANES:
        raise SolverError(f"{where}.reflect must be a plane ({', '.join(PLANES)}), "
                          f"e.g. {{reflect: {{plane: xy}}}}, not {value!r}")
    flipped = AXES.index(next(a for a in AXES if a not in plane))
    rule = ", ".join(f"{a}' = −{a}" if i == flipped else f"{a}' = {a}"
                     for i, a in enumerate(AXES))
    return Operation("reflect", (flipped,), f"reflect through the {plane} plane", rule)


def _shear(spec: Mapping[str, Any], where: str) -> Operation:
    """``{shear: {z: [shx, shy], ref: zref}}`` (and likewise relative to x or y).

    >>> _shear({"shear": {"z": [2, 1], "ref": 1}}, "op").rule
    "x' = x + shx·(z − 1), y' = y + shy·(z − 1), z' = z"
    """
    value = spec["shear"]
    axes = [a for a in AXES if isinstance(value, Mapping) and a in value]
    if not isinstance(value, Mapping) or len(axes) != 1 or set(value) - {*AXES, "ref"}:
        raise SolverError(f"{where}.shear must name one axis, e.g. {{z: [shx, shy], "
                          f"ref: zref}}, not {value!r}")
    axis = axes[0]
    factors = vector(value[axis], 2, f"{where}.shear.{axis}")
    ref = number(value.get("ref", 0), f"{where}.shear.ref")
    others = [AXES[i] for i in _SHEARED[axis]]
    rule = ", ".join(f"{o}' = {o} + sh{o}·{offset_text(axis, ref)}" for o in others)
    text = (f"shear relative to {axis} (ref {axis} = {show(ref)}): "
            + ", ".join(f"{o} by {show(f)}" for o, f in zip(others, factors)))
    return Operation("shear", (AXES.index(axis), factors, ref), text,
                     f"{rule}, {axis}' = {axis}")


_PARSERS = {"translate": _translate, "rotate": _rotate, "scale": _scale,
            "reflect": _reflect, "shear": _shear}


def parse(spec: Mapping[str, Any], where: str) -> Operation:
    """One operation of the problem's list.

    >>> parse({"rotate": 90, "axis": "x"}, "op").rule
    "y' = y·cos θ − z·sin θ, z' = y·sin θ + z·cos θ, x' = x"
    """
    return _PARSERS[operation_name(spec, where, MODIFIERS)](spec, where)


# --- matrices -----------------------------------------------------------------------------

def _homogeneous(m: list[list[Any]]) -> Matrix:
    """A 3×3 linear part as a 4×4 homogeneous matrix.

    >>> _homogeneous([[1, 0, 0], [0, 1, 0], [0, 0, 1]])[3]
    (0, 0, 0, 1)
    """
    return tuple(tuple(normalize(v) for v in (*r, 0)) for r in m) + ((0, 0, 0, 1),)


def _rotation(args: tuple[Any, ...], variant: str) -> Matrix:
    """Rodrigues' formula about the unit vector of v: exact in Q(√2, √3) when |v| is.

    >>> _rotation((90, 1, (0, 0, 0), (1, 1, 0), None), "")[0][:3]
    (Fraction(1, 2), Fraction(1, 2), Surd<√2/2>)
    """
    angle, turn, point, v, label = args
    if variant == "rotation_direction":
        turn = -turn
    c, s = trig(angle, variant)
    s = normalize(s * turn)
    n2 = sum(x * x for x in v)
    length = sqrt(n2)
    u = [divide(x, length) for x in v]
    cross = [[0, -u[2], u[1]], [u[2], 0, -u[0]], [-u[1], u[0], 0]]
    r = [[(c if i == j else 0) + s * cross[i][j] + (1 - c) * divide(v[i] * v[j], n2)
          for j in range(3)] for i in range(3)]
    if variant == "sin_sign" and label is not None:
        i, j = _TURNS[label]
        r[j][i] = -r[j][i]  # both sin θ terms with the same sign
    return about(_homogeneous(r), point, variant)


def _scaling(args: tuple[Any, ...], variant: str) -> Matrix:
    """T(f)·S(sx, sy, sz)·T(−f).

    >>> _scaling(((2, 2, 2), (1, 1, 1)), "")[0]
    (2, 0, 0, -1)
    """
    factors, pivot = args
    return about(scaling(factors), pivot, variant)


def _translation(args: tuple[Any, ...], variant: str) -> Matrix:
    """T(tx, ty, tz); ``translate_sign`` subtracts the offsets.

    >>> _translation(((1, 2, 3),), "")[2]
    (0, 0, 1, 3)
    """
    (t,) = args
    return translation([-v for v in t] if variant == "translate_sign" else t)


def _reflection(args: tuple[Any, ...], variant: str) -> Matrix:
    """The identity with the flipped axis negated.

    >>> _reflection((2,), "")[2]
    (0, 0, -1, 0)
    """
    (flipped,) = args
    return scaling([-1 if i == flipped else 1 for i in range(3)])


def _shearing(args: tuple[Any, ...], variant: str) -> Matrix:
    """The two other coordinates move by their factor times (axis − ref).

    >>> _shearing((2, (2, 1), 1), "")[:2]
    ((1, 0, 2, -2), (0, 1, 1, -1))
    """
    axis, factors, ref = args
    if variant == "shear_no_ref":
        ref = 0
    elif variant == "shear_ref_sign":
        ref = -ref
    m = [list(r) for r in identity(4)]
    for other, f in zip(_SHEARED[AXES[axis]], factors):
        m[other][axis] = f
        m[other][3] = normalize(-f * ref)
    return tuple(tuple(r) for r in m)


_BUILDERS = {"translate": _translation, "rotate": _rotation, "scale": _scaling,
             "reflect": _reflection, "shear": _shearing}


def build(op: Operation, variant: str = "") -> Matrix:
    """An operation's 4×4 matrix for column vectors, under a variant of its rule.

    >>> build(parse({"rotate": 90, "axis": "z"}, "op"))[:2]
    ((0, -1, 0, 0), (1, 0, 0, 0))
    >>> build(parse({"rotate": 120, "axis": {"through": [[0, 0, 0], [1, 1, 1]]}}, "op"))[0]
    (0, 0, 1, 0)
    """
    return _BUILDERS[op.name](op.args, variant)


# --- the problem file's schema ------------------------------------------------------------

OPERATION_SCHEMA = {
    "type": "object",
    "minProperties": 1,
    "additionalProperties": False,
    "properties": {
        "translate": vector_schema(3),
        "rotate": NUMBER_SCHEMA,
        "direction": {"enum": ["ccw", "cw"]},
        "axis": {"anyOf": [
            {"enum": ["x", "y", "z"]},
            {"type": "object", "additionalProperties": False, "required": ["through"],
             "properties": {"through": {"type": "array", "items": vector_schema(3),
                                        "minItems": 2, "maxItems": 2}}},
        ]},
        "about": vector_schema(3),
        "scale": {"anyOf": [NUMBER_SCHEMA, vector_schema(3)]},
        "reflect": {"anyOf": [
            {"enum": list(PLANES)},
            {"type": "object", "additionalProperties": False, "required": ["plane"],
             "properties": {"plane": {"enum": list(PLANES)}}},
        ]},
        "shear": {"type": "object", "additionalProperties": False, "minProperties": 1,
                  "properties": {"x": vector_schema(2), "y": vector_schema(2),
                                 "z": vector_schema(2), "ref": NUMBER_SCHEMA}},
    },
}

KIND = make_kind(name="transform_3d", title="3D transformations", dim=3,
                 operation_schema=OPERATION_SCHEMA, parse=parse, build=build,
                 doc=__doc__ or "")
