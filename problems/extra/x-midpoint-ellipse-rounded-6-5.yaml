id: x-midpoint-ellipse-rounded-6-5
title: "Hard case: midpoint ellipse rx = 6, ry = 5 with H&B's rounded start values"
statement: >-
  Midpoint ellipse rx = 6, ry = 5, with the start values rounded half up as in Hearn & Baker's
  C code. The exact p2_0 is +1/4; rounded, it is 0, which steps diagonally to (6, 2).
kind: midpoint_ellipse
given: {rx: 6, ry: 5}
options: {p1_0: rounded}
marks: 6
