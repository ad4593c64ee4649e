id: x-viewport-point-outside-window
title: "Window (0,0)-(10,10) to viewport (100,100)-(200,150), one point outside the window"
source: "extra"
statement: >-
  Map P(5, 5) and Q(12, −2) from the window (0, 0)-(10, 10) to the viewport
  (100, 100)-(200, 150). Q lies outside the window: the mapping still applies (it lands
  outside the viewport, and clipping would remove it).
kind: window_to_viewport
given:
  window: {xmin: 0, ymin: 0, xmax: 10, ymax: 10}
  viewport: {xmin: 100, ymin: 100, xmax: 200, ymax: 150}
  points: {P: [5, 5], Q: [12, -2]}
marks: 3
