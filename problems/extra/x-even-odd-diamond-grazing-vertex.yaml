id: x-even-odd-diamond-grazing-vertex
title: "Hard case: even-odd test, the ray grazes the bottom vertex of a diamond"
statement: >-
  Even-odd test for P(1, 0) and the diamond (2, 0), (4, 2), (2, 4), (0, 2): the ray towards
  +x touches the diamond only at its bottom vertex (2, 0). Under the half-open rule both
  edges at that vertex cross (each has one endpoint above y = 0), so the count is 2:
  outside.
kind: even_odd_test
given:
  polygon: [[2, 0], [4, 2], [2, 4], [0, 2]]
  point: [1, 0]
marks: 3
