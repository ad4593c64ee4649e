id: x-transform-reflect-about-y-equals-x-plus-2
title: "Reflect triangle A(1,1) B(4,2) C(2,0) about the line y = x + 2"
source: "extra"
statement: >-
  Reflect the triangle A(1, 1), B(4, 2), C(2, 0) about the line y = x + 2.
# The composite of translating (0, −2), reflecting about y = x and translating back is
# x' = y − 2, y' = x + 2.
kind: transform_2d
given:
  points: {A: [1, 1], B: [4, 2], C: [2, 0]}
  operations:
    - reflect: {line: {m: 1, c: 2}}
marks: 5
