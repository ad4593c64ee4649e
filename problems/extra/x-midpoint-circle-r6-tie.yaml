id: x-midpoint-circle-r6-tie
title: "Hard case: midpoint circle r = 6 with a tie (p = 0)"
statement: "Midpoint circle with radius 6 at the origin: p reaches 0 at k = 3, which steps diagonally (p >= 0)."
kind: midpoint_circle
given: {radius: 6}
marks: 3
