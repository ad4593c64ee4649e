id: u1-q11-midpoint-ellipse-8-6
title: "Unit 1 Q11: midpoint ellipse rx = 8, ry = 6, first quadrant"
source: "Unit 1 Q11"
statement: >-
  Calculate intermediate pixel positions (for the first quadrant) for the ellipse with
  rx = 8, ry = 6 and centre at the origin.
kind: midpoint_ellipse
given: {rx: 8, ry: 6, center: [0, 0]}
options: {plot: quadrant}
marks: 6
