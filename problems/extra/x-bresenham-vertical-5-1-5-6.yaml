id: x-bresenham-vertical-5-1-5-6
title: "Hard case: a vertical Bresenham line (5,1) to (5,6)"
kind: bresenham_line
given: {start: [5, 1], end: [5, 6]}
marks: 2
