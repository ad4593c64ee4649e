id: u1-q13a-bresenham-9-18-14-22
title: "Unit 1 Q13a: Bresenham line (9,18) to (14,22)"
source: "Unit 1 Q13a"
statement: "Bresenham: calculate the points between the starting coordinates (9, 18) and ending coordinates (14, 22)."
kind: bresenham_line
given: {start: [9, 18], end: [14, 22]}
marks: 3
