"""Flood fill: repaint the pixels of the seed's colour connected to ``seed``.

The textbook's recursive procedure (Hearn & Baker's ``floodFill4``)::

    floodFill(x, y): if pixel (x, y) still has the seed's original colour:
        colour it with the fill colour, then floodFill each neighbour in turn

Any other colour stops it, boundary or not, so of a two-coloured interior only the
seed's colour is repainted. Neighbours are tried in ``options.order`` as for boundary
fill: ``hb`` (default) right, left, down, up (then the four diagonals when
``connectivity: 8``), ``gfg`` right, down, left, up, or a list of [dx, dy]. ``grid`` rows
are top row first, x the column and y the row (y grows downward). Row k is the k-th
pixel coloured; the result is the filled set.

GeeksforGeeks' flood-fill example: the 2s reached from (4, 4) become 3s.

>>> from reference.kind import solve
>>> screen = ["11111111", "11111100", "10011011", "12222010",
...           "11122010", "11122220", "11111211", "11111221"]
>>> t = solve(KIND, {"grid": screen, "seed": [4, 4], "fill": "3"})
>>> len(t.rows), t.rows[:3]
(13, ({'k': 0, 'x': 4, 'y': 4}, {'k': 1, 'x': 3, 'y': 4}, {'k': 2, 'x': 3, 'y': 5}))
"""

from __future__ import annotations

from reference import fill_common as fc

KIND = fc.make_kind("flood", "flood_fill", "Flood fill", __doc__ or "")
prepare = KIND.prepare
