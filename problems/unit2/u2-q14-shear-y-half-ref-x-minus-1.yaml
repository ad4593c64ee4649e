id: u2-q14-shear-y-half-ref-x-minus-1
title: "Unit 2 Q14: y-shear of the unit square, shy = 1/2 relative to x = −1"
source: "Unit 2 Q14"
statement: >-
  Shear the unit square in y direction with shear parameter ½ relative to line x=(-1).
kind: transform_2d
given:
  points: {A: [0, 0], B: [1, 0], C: [1, 1], D: [0, 1]}
  operations:
    - shear: {y: 0.5, ref_x: -1}
marks: 5
