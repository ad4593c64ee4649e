id: u1-q08-dda-2-2-6-6
title: "Unit 1 Q8: DDA line A(2,2) to B(6,6)"
source: "Unit 1 Q8"
statement: "Draw line AB with coordinates A(2,2) and B(6,6) using the Digital Differential Analyzer (DDA)."
kind: dda_line
given: {start: [2, 2], end: [6, 6]}
marks: 3
