id: x-transform-3d-rotate-arbitrary-axis
title: "Rotate P(2,0,0) and Q(1,1,0) 90° about the axis through (1,0,0) and (2,1,1)"
source: "extra"
statement: >-
  Rotate the points P(2, 0, 0) and Q(1, 1, 0) by 90° about the axis through A(1, 0, 0)
  and B(2, 1, 1), counter-clockwise when looking from B towards A.
# u = (1, 1, 1)/√3, so the answer is exact with √3: P' = (4/3, 1/3 + √3/3, 1/3 − √3/3).
kind: transform_3d
given:
  points: {P: [2, 0, 0], Q: [1, 1, 0]}
  operations:
    - rotate: 90
      axis: {through: [[1, 0, 0], [2, 1, 1]]}
marks: 6
