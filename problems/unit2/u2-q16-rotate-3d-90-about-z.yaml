id: u2-q16-rotate-3d-90-about-z
title: "Unit 2 Q16: rotate P(5,5,5) 90° about the z-axis (counter-clockwise)"
source: "Unit 2 Q16"
statement: "Rotate the point P(5,5,5) 90 degrees about Z-axis."
# Reading (as the worked answer): counter-clockwise, the positive sense of Rz.
kind: transform_3d
given:
  points: {P: [5, 5, 5]}
  operations:
    - {rotate: 90, axis: z}
marks: 4
