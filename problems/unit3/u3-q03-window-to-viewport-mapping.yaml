id: u3-q03-window-to-viewport-mapping
title: "Unit 3 Q3: map three points of the window (20,40)-(80,80) to the viewport (30,40)-(60,70)"
source: "Unit 3 Q3 (explanation in the bank; numbers added)"
statement: >-
  A window has corners (20, 40) and (80, 80) in world coordinates; the viewport has
  corners (30, 40) and (60, 70) in device coordinates. Find the scale factors sx and sy,
  and map the points P(30, 80), Q(50, 60) and R(80, 40) to the viewport.
# sx ≠ sy, and no minimum is 0, so swapped scale factors or a forgotten − xwmin show.
kind: window_to_viewport
given:
  window: {xmin: 20, ymin: 40, xmax: 80, ymax: 80}
  viewport: {xmin: 30, ymin: 40, xmax: 60, ymax: 70}
  points: {P: [30, 80], Q: [50, 60], R: [80, 40]}
marks: 4
