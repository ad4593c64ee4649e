id: u2-q20-scale-square-4-6
title: "Unit 2 Q20: scale square A(0,3) B(3,3) C(3,0) D(0,0) by sx = 4, sy = 6"
source: "Unit 2 Q20"
statement: >-
  Given a square object with coordinate points A(0,3), B(3,3), C(3,0), D(0,0). Apply the
  scaling parameter 4 towards X axis and 6 towards Y axis and obtain the new coordinates
  of the object.
kind: transform_2d
given:
  points: {A: [0, 3], B: [3, 3], C: [3, 0], D: [0, 0]}
  operations:
    - scale: [4, 6]
marks: 5
