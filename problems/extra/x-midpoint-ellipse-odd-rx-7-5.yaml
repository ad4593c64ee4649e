id: x-midpoint-ellipse-odd-rx-7-5
title: "Hard case: midpoint ellipse with odd rx, rx = 7, ry = 5"
statement: "Midpoint ellipse rx = 7, ry = 5 at the origin: p1_0 = 25 - 245 + 49/4 = -831/4 is not an integer."
kind: midpoint_ellipse
given: {rx: 7, ry: 5}
marks: 6
