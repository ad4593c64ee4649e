id: u3-q04-workstation-row-convention
title: "Unit 3 Q4: workstation transformation VT = T·S·T1 (row vectors) for monitor 2"
source: "Unit 3 Q4 (explanation in the bank; numbers added)"
statement: >-
  On monitor 2 the workstation window WS2 selects the part 0.5 <= x <= 1,
  0.25 <= y <= 0.75 of normalized space, shown in the viewport from (100, 200) to
  (500, 500) pixels. Write VT = T·S·T1 as in the notes (row vectors, translations in the
  bottom row: T translates the window to the origin, S scales it to the viewport's size,
  T1 translates it to the viewport's position), and map the circle's centre C(0.75, 0.5)
  and its rightmost point E(1, 0.5).
kind: window_to_viewport
given:
  window: {xmin: 0.5, ymin: 0.25, xmax: 1, ymax: 0.75}
  viewport: {xmin: 100, ymin: 200, xmax: 500, ymax: 500}
  points: {C: [0.75, 0.5], E: [1, 0.5]}
options: {convention: row}
marks: 6
