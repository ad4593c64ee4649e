id: u1-q12b-dda-5-6-13-10
title: "Unit 1 Q12b: DDA line (5,6) to (13,10)"
source: "Unit 1 Q12b"
statement: "DDA: calculate the points between the starting point (5, 6) and ending point (13, 10)."
kind: dda_line
given: {start: [5, 6], end: [13, 10]}
marks: 2
