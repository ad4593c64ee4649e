"""Boundary fill: colour the region around ``seed`` up to the ``boundary`` colour.

The textbook's recursive procedure (Hearn & Baker's ``boundaryFill4``)::

    boundaryFill(x, y): if pixel (x, y) is neither the boundary nor the fill colour:
        colour it with the fill colour, then boundaryFill each neighbour in turn

A pixel of any other colour is repainted, so a multi-coloured interior is filled whole.
Neighbours are tried in ``options.order``: ``hb`` (default) right (x+1, y), left (x−1, y),
down (x, y+1), up (x, y−1), and for ``connectivity: 8`` then (x+1, y+1), (x−1, y+1),
(x+1, y−1), (x−1, y−1); ``gfg`` right, down, left, up (GeeksforGeeks' code); or a list of
[dx, dy]. ``grid`` rows are top row first, x the column and y the row (y grows downward).
Row k is the k-th pixel coloured; the result is the filled set. With
``grade_order: false`` only the filled set is marked.

The oracle's 4- vs 8-connected example (TheAlgorithms' BoundaryFill test): the two 2x2
pockets touch only at a corner, so only the 8-connected fill reaches the second.

>>> from reference.kind import solve
>>> grid = [".......", ".####..", ".#..#..", ".#..###", ".###..#", "...#..#", "...####"]
>>> t4 = solve(KIND, {"grid": grid, "seed": [2, 2]})
>>> [(r["x"], r["y"]) for r in t4.rows]
[(2, 2), (3, 2), (3, 3), (2, 3)]
>>> len(solve(KIND, {"grid": grid, "seed": [2, 2], "connectivity": 8}).result["pixels"])
8
"""

from __future__ import annotations

from reference import fill_common as fc

KIND = fc.make_kind("boundary", "boundary_fill", "Boundary fill", __doc__ or "")
prepare = KIND.prepare
