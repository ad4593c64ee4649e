id: u2-q09-rotate-90-cw-triangle
title: "Unit 2 Q9: rotate triangle A(5,4) B(8,3) C(8,8) 90° clockwise about the origin"
source: "Unit 2 Q9"
statement: >-
  Locate the new position of the triangle [A(5,4), B(8,3), C(8,8)] after its rotation by
  90 degree clockwise about the origin.
kind: transform_2d
given:
  points: {A: [5, 4], B: [8, 3], C: [8, 8]}
  operations:
    - {rotate: 90, direction: cw}
marks: 4
