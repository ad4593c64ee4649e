id: u1-q15a-bresenham-circle-r8
title: "Unit 1 Q15a: Bresenham circle r = 8, centre (0,0)"
source: "Unit 1 Q15a"
statement: "Given the centre (0, 0) and radius 8, generate all the points to form a circle (Bresenham's circle algorithm)."
kind: bresenham_circle
given: {radius: 8, center: [0, 0]}
marks: 3
