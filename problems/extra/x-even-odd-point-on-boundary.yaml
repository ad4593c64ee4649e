id: x-even-odd-point-on-boundary
title: "Hard case: even-odd test for a point on the boundary"
statement: >-
  Even-odd test for P(2, 0), the midpoint of the bottom edge of the square (0, 0), (4, 0),
  (4, 4), (0, 4). The rows follow the half-open rule (the right edge crosses at x = 4, the
  bottom edge lies on the ray's line and is not counted), but a point on an edge is neither
  inside nor outside: the answer is "boundary".
kind: even_odd_test
given:
  polygon: [[0, 0], [4, 0], [4, 4], [0, 4]]
  point: [2, 0]
marks: 3
