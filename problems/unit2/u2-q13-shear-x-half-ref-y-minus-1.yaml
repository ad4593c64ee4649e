id: u2-q13-shear-x-half-ref-y-minus-1
title: "Unit 2 Q13: x-shear of the unit square, shx = 1/2 relative to y = −1"
source: "Unit 2 Q13"
statement: >-
  Shear the unit square in x direction with shear parameter ½ relative to line y=(-1).
# The unit square as the worked answer names it: A(0,0) B(1,0) C(1,1) D(0,1).
kind: transform_2d
given:
  points: {A: [0, 0], B: [1, 0], C: [1, 1], D: [0, 1]}
  operations:
    - shear: {x: 0.5, ref_y: -1}
marks: 5
