id: x-winding-hole-polygon-zero
title: "Hard case: winding number 0 inside a polygon's hole"
statement: >-
  Winding number at P(0, 0) of the polygon (2, 2), (-2, 2), (-2, -2), (2, -2), (1, 1),
  (1, -1), (-1, -1), (-1, 1): the outer square goes counter-clockwise and the inner one
  clockwise, so their crossings cancel and P, in the hole, is outside.
kind: winding_number
given:
  polygon: [[2, 2], [-2, 2], [-2, -2], [2, -2], [1, 1], [1, -1], [-1, -1], [-1, 1]]
  point: [0, 0]
marks: 3
