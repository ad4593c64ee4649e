id: u1-q14a-midpoint-circle-r10
title: "Unit 1 Q14a: midpoint circle r = 10, centre (0,0)"
source: "Unit 1 Q14a"
statement: "Given the centre (0, 0) and radius 10, generate all the points to form a circle (midpoint circle algorithm)."
kind: midpoint_circle
given: {radius: 10, center: [0, 0]}
marks: 3
