id: u1-q12c-dda-1-7-11-17
title: "Unit 1 Q12c: DDA line (1,7) to (11,17)"
source: "Unit 1 Q12c"
statement: "DDA: calculate the points between the starting point (1, 7) and ending point (11, 17)."
kind: dda_line
given: {start: [1, 7], end: [11, 17]}
marks: 2
