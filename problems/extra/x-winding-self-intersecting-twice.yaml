id: x-winding-self-intersecting-twice
title: "Hard case: winding number 2 of a self-intersecting polygon"
statement: >-
  Winding number of the polygon (1, 2), (-2, 2), (-2, -2), (2, -2), (2, 1), (-1, 1),
  (-1, -1), (1, -1), which winds twice about the origin, at P(0, 0), by ray crossings.
kind: winding_number
given:
  polygon: [[1, 2], [-2, 2], [-2, -2], [2, -2], [2, 1], [-1, 1], [-1, -1], [1, -1]]
  point: [0, 0]
marks: 3
