id: u2-q11-two-scalings-line-pq
title: "Unit 2 Q11: line p(2,2) q(8,8) scaled by (2, 2) then (3, 3) (two steps)"
source: "Unit 2 Q11"
statement: >-
  Obtain the final coordinates after two scaling on line pq [p(2,2), q(8,8)] with scaling
  factors are (2,2) and (3,3) respectively.
# Reading: both scalings about the origin, the second applied to the first's result.
kind: transform_2d
given:
  points: {p: [2, 2], q: [8, 8]}
  operations:
    - scale: [2, 2]
    - scale: [3, 3]
marks: 5
