id: u2-q17-scale-3d-line-ab
title: "Unit 2 Q17: scale line A(10,20,10) B(20,30,30) by S(3, 2, 4)"
source: "Unit 2 Q17"
statement: >-
  Scale the line AB with coordinates (10,20,10) and (20,30,30) respectively with scale
  factor S(3,2,4).
kind: transform_3d
given:
  points: {A: [10, 20, 10], B: [20, 30, 30]}
  operations:
    - scale: [3, 2, 4]
marks: 4
