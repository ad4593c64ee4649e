id: u1-q15b-bresenham-circle-r10-center-10-10
title: "Unit 1 Q15b: Bresenham circle r = 10, centre (10,10)"
source: "Unit 1 Q15b"
statement: "Given the centre (10, 10) and radius 10, generate all the points to form a circle (Bresenham's circle algorithm)."
kind: bresenham_circle
given: {radius: 10, center: [10, 10]}
marks: 3
