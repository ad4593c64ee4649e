id: x-bresenham-tie-2-3-12-8
title: "Hard case: Bresenham ties (p_k = 0), (2,3) to (12,8)"
statement: "Bresenham from (2, 3) to (12, 8): p0 = 0, and p alternates 0 / -10. A tie steps the minor axis (p_k >= 0)."
kind: bresenham_line
given: {start: [2, 3], end: [12, 8]}
marks: 4
