id: x-midpoint-circle-r1
title: "Hard case: midpoint circle r = 1"
statement: "Midpoint circle with radius 1 at the origin: p0 = 0, so the first step already goes diagonally."
kind: midpoint_circle
given: {radius: 1}
marks: 2
