id: u1-q10-midpoint-circle-r10-center-1-1
title: "Unit 1 Q10: midpoint circle r = 10, centre (1,1), one octant"
source: "Unit 1 Q10"
statement: >-
  Draw circle with radius r = 10 and centre (1, 1), only one octant (x = 0 to x = y),
  using the midpoint circle algorithm.
# "Only one octant": the result is the octant's own pixels, translated to the centre.
kind: midpoint_circle
given: {radius: 10, center: [1, 1]}
options: {plot: octant}
marks: 6
