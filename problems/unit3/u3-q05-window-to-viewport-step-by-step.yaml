id: u3-q05-window-to-viewport-step-by-step
title: "Unit 3 Q5: window (−10,−5)-(10,5) to a 640×480 viewport, step by step"
source: "Unit 3 Q5 (explanation in the bank; numbers added)"
statement: >-
  The window is −10 <= xw <= 10, −5 <= yw <= 5 and the viewport is the whole 640 × 480
  screen, (0, 0) to (640, 480). Following the step-by-step formulas (the point's position
  within the window, then within the viewport), map A(0, 0), B(5, 2.5), C(−10, 5) and
  D(7.5, −2.5).
kind: window_to_viewport
given:
  window: {xmin: -10, ymin: -5, xmax: 10, ymax: 5}
  viewport: {xmin: 0, ymin: 0, xmax: 640, ymax: 480}
  points: {A: [0, 0], B: [5, 2.5], C: [-10, 5], D: [7.5, -2.5]}
marks: 5
