id: x-bresenham-steep-3-2-6-11
title: "Hard case: a steep Bresenham line (3,2) to (6,11)"
statement: "Bresenham from (3, 2) to (6, 11): |m| > 1, so y is the driving axis and p0 = 2dx - dy."
kind: bresenham_line
given: {start: [3, 2], end: [6, 11]}
marks: 4
