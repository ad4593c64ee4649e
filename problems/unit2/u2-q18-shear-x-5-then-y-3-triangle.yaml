id: u2-q18-shear-x-5-then-y-3-triangle
title: "Unit 2 Q18: triangle sheared by 5 in x, then the result by 3 in y (two steps)"
source: "Unit 2 Q18"
statement: >-
  Given a triangle with points (1,1), (0,0) and (1,0). Apply shear parameter 5 on X axis
  and 3 on Y axis and find out the new coordinates of the object.
# Reading (as the worked answer): two shears one after the other, the y-shear applied to
# the x-sheared points. (A simultaneous x-y shear, {shear: {x: 5, y: 3}}, would give
# (6, 4), (0, 0), (1, 3) instead.) The points are named A, B, C in the order given.
kind: transform_2d
given:
  points: {A: [1, 1], B: [0, 0], C: [1, 0]}
  operations:
    - shear: {x: 5}
    - shear: {y: 3}
marks: 5
