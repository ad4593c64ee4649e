id: u2-q15-translate-3d-point
title: "Unit 2 Q15: translate P(10,10,10) by T(10, 20, 5)"
source: "Unit 2 Q15"
statement: >-
  Translate the given point P(10,10,10) into 3D space with translation factor T(10,20,5).
kind: transform_3d
given:
  points: {P: [10, 10, 10]}
  operations:
    - translate: [10, 20, 5]
marks: 4
