id: x-dda-negative-0-0-m5-m3
title: "Hard case: DDA towards negative coordinates, (0,0) to (-5,-3)"
statement: "DDA from (0, 0) to (-5, -3). Round half up is floor(v + 1/2); truncating (int)(v + 0.5) is wrong for negative values."
kind: dda_line
given: {start: [0, 0], end: [-5, -3]}
marks: 3
