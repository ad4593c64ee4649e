id: x-bresenham-right-to-left-30-18-20-10
title: "Hard case: Bresenham drawn right to left, (30,18) to (20,10)"
statement: >-
  Bresenham from (30, 18) to (20, 10), traversed in that direction: x and y both decrease.
  The pixels differ from the left-to-right line wherever p_k = 0 would occur; here none does.
kind: bresenham_line
given: {start: [30, 18], end: [20, 10]}
marks: 4
