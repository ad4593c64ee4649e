id: u1-q09-bresenham-2-2-6-6
title: "Unit 1 Q9: Bresenham line A(2,2) to B(6,6)"
source: "Unit 1 Q9"
statement: "Draw line AB with coordinates A(2,2) and B(6,6) using Bresenham's line algorithm."
kind: bresenham_line
given: {start: [2, 2], end: [6, 6]}
marks: 4
