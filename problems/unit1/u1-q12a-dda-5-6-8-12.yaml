id: u1-q12a-dda-5-6-8-12
title: "Unit 1 Q12a: DDA line (5,6) to (8,12)"
source: "Unit 1 Q12a"
statement: "DDA: calculate the points between the starting point (5, 6) and ending point (8, 12)."
# x = 6.5 at k = 3: round half up plots 7, Python's round() would plot 6.
kind: dda_line
given: {start: [5, 6], end: [8, 12]}
marks: 2
