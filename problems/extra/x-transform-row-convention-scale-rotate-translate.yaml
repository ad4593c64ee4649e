id: x-transform-row-convention-scale-rotate-translate
title: "Scale by 2, rotate 45°, translate by (1, 1), with row vectors (P' = P·M)"
source: "extra"
statement: >-
  Using row vectors (P' = P·M, translations in the bottom row), scale the points A(1, 0)
  and B(0, 1) by 2 about the origin, rotate them 45° counter-clockwise, then translate
  them by (1, 1). Give each step's matrix and the composite M = S·R·T.
kind: transform_2d
given:
  points: {A: [1, 0], B: [0, 1]}
  operations:
    - scale: 2
    - rotate: 45
    - translate: [1, 1]
options: {convention: row}
marks: 6
