id: x-winding-angles-outside-notch
title: "Hard case: winding number by angles for a point in a notch (sum 0)"
statement: >-
  Winding number by summing subtended angles of the polygon (0, 0), (6, 0), (6, 6), (3, 2),
  (0, 6) about P(3, 4), which lies in the notch above the vertex (3, 2): the signed angles
  add up to 0°, so P is outside.
kind: winding_number
given:
  polygon: [[0, 0], [6, 0], [6, 6], [3, 2], [0, 6]]
  point: [3, 4]
options: {method: angles}
tolerance: {abs: 0.5}
marks: 3
