id: u2-q12-reflect-x-axis-triangle
title: "Unit 2 Q12: reflect triangle A(10,10) B(15,15) C(20,10) about the x-axis"
source: "Unit 2 Q12"
statement: >-
  Find the coordinates after reflection of the triangle [A(10,10), B(15,15), C(20,10)]
  about x axis.
kind: transform_2d
given:
  points: {A: [10, 10], B: [15, 15], C: [20, 10]}
  operations:
    - reflect: x
marks: 4
