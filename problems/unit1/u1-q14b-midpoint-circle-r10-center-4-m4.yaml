id: u1-q14b-midpoint-circle-r10-center-4-m4
title: "Unit 1 Q14b: midpoint circle r = 10, centre (4,-4)"
source: "Unit 1 Q14b"
statement: "Given the centre (4, -4) and radius 10, generate all the points to form a circle (midpoint circle algorithm)."
kind: midpoint_circle
given: {radius: 10, center: [4, -4]}
marks: 3
