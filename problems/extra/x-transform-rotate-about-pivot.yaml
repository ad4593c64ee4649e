id: x-transform-rotate-about-pivot
title: "Rotate triangle A(2,2) B(4,2) C(4,4) 90° counter-clockwise about the pivot (2, 2)"
source: "extra"
statement: >-
  Rotate the triangle A(2, 2), B(4, 2), C(4, 4) by 90° counter-clockwise about the point
  (2, 2). Give the matrix T(2, 2)·R(90°)·T(−2, −2) and the new vertices.
# About the origin instead of the pivot gives (−2, 2), (−2, 4), (−4, 4): wrong_pivot.
kind: transform_2d
given:
  points: {A: [2, 2], B: [4, 2], C: [4, 4]}
  operations:
    - {rotate: 90, about: [2, 2]}
marks: 5
