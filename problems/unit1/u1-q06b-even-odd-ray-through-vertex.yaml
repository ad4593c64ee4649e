id: u1-q06b-even-odd-ray-through-vertex
title: "Unit 1 Q6b: even-odd test, a point outside whose ray passes through a vertex"
source: "Unit 1 Q6"
statement: >-
  Use the even-odd rule to decide whether the point P(3, 4) lies inside the polygon
  A(1, 0), B(9, 1), C(10, 8), D(2, 8), E(6, 4). P lies in the polygon's notch, and the ray
  from P towards +x passes through the vertex E(6, 4). For each edge AB, BC, CD, DE, EA
  (edges 1 to 5) say whether it crosses the ray under the half-open rule (exactly one
  endpoint has y > 4, the crossing at x > 3; a vertex on the ray is not above it) and, if
  it does, the x where it meets y = 4. Count the crossings and state whether P is inside.
kind: even_odd_test
given:
  polygon: [[1, 0], [9, 1], [10, 8], [2, 8], [6, 4]]
  point: [3, 4]
marks: 4
