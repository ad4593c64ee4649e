id: x-bresenham-horizontal-1-4-7-4
title: "Hard case: a horizontal Bresenham line (1,4) to (7,4)"
kind: bresenham_line
given: {start: [1, 4], end: [7, 4]}
marks: 2
