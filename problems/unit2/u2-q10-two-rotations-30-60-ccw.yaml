id: u2-q10-two-rotations-30-60-ccw
title: "Unit 2 Q10: P(6,9) rotated 30° then 60° (counter-clockwise, two steps)"
source: "Unit 2 Q10"
statement: >-
  Obtain the final coordinates after two rotations on point p(6,9) with rotation angles
  30 degree and 60 degree respectively.
# Reading (as the worked answer): both rotations counter-clockwise about the origin, done
# as two steps, the 60° rotation applied to the point the 30° rotation gave. The first step
# is exact: (3√3 − 9/2, 3 + 9√3/2); a value rounded to 2 decimals is within tolerance.
kind: transform_2d
given:
  points: {P: [6, 9]}
  operations:
    - rotate: 30
    - rotate: 60
marks: 5
