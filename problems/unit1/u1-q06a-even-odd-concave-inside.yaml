id: u1-q06a-even-odd-concave-inside
title: "Unit 1 Q6a: even-odd test, a point inside a concave polygon"
source: "Unit 1 Q6"
statement: >-
  Explain the inside-outside test with an example. Use the even-odd (odd parity) rule to
  decide whether the point P(2, 5) lies inside the concave polygon A(1, 1), B(10, 1),
  C(10, 8), D(7, 8), E(5, 4), F(3, 8), G(1, 8). Draw a ray from P towards +x. For each
  edge AB, BC, ..., GA (edges 1 to 7) say whether it crosses the ray (half-open rule:
  exactly one endpoint has y > 5, and the crossing lies at x > 2) and, if it does, the x
  where it meets the line y = 5. Count the crossings and state whether P is inside.
kind: even_odd_test
given:
  polygon: [[1, 1], [10, 1], [10, 8], [7, 8], [5, 4], [3, 8], [1, 8]]
  point: [2, 5]
marks: 4
