id: u2-q08-translate-triangle-2-1
title: "Unit 2 Q8: translate triangle A(10,10) B(15,15) C(20,10) by (2, 1)"
source: "Unit 2 Q8"
statement: >-
  Translate the triangle [A(10,10), B(15,15), C(20,10)] 2 units in x direction and 1 unit
  in y direction.
kind: transform_2d
given:
  points: {A: [10, 10], B: [15, 15], C: [20, 10]}
  operations:
    - translate: [2, 1]
marks: 4
