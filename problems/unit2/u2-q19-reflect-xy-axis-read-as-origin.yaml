id: u2-q19-reflect-xy-axis-read-as-origin
title: "Unit 2 Q19: reflect triangle A(3,4) B(6,4) C(5,6) on the \"XY axis\", read as through the origin"
source: "Unit 2 Q19"
statement: >-
  Given a triangle with coordinate points A(3,4), B(6,4), C(5,6). Apply the reflection on
  the XY axis and obtain the new coordinates of the object.
# Reading (as the worked answer): "the XY axis" is a reflection through the origin,
# x' = −x, y' = −y. (Reflecting about the x-axis and then the y-axis gives the same points.)
kind: transform_2d
given:
  points: {A: [3, 4], B: [6, 4], C: [5, 6]}
  operations:
    - reflect: origin
marks: 5
