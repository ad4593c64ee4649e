id: x-dda-steep-1-1-4-9
title: "Hard case: a steep DDA line (1,1) to (4,9)"
statement: "DDA from (1, 1) to (4, 9): y is the driving axis, x_inc = 0.375, and x = 2.5 at k = 4."
kind: dda_line
given: {start: [1, 1], end: [4, 9]}
marks: 3
