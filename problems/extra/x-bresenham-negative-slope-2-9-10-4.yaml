id: x-bresenham-negative-slope-2-9-10-4
title: "Hard case: a Bresenham line with negative slope (2,9) to (10,4)"
statement: "Bresenham from (2, 9) to (10, 4): x increases while y decreases."
kind: bresenham_line
given: {start: [2, 9], end: [10, 4]}
marks: 4
