id: x-transform-3d-shear-then-reflect
title: "Shear relative to z = 1 (shx = 2, shy = 1), then reflect through the xy plane"
source: "extra"
statement: >-
  Shear the points A(1, 1, 1) and B(2, 0, 3) relative to the plane z = 1 with
  x' = x + 2(z − 1), y' = y + (z − 1), then reflect the result through the xy plane.
kind: transform_3d
given:
  points: {A: [1, 1, 1], B: [2, 0, 3]}
  operations:
    - shear: {z: [2, 1], ref: 1}
    - reflect: {plane: xy}
marks: 5
