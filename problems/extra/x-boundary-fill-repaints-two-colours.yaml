id: x-boundary-fill-repaints-two-colours
title: "Hard case: boundary fill repaints a two-coloured interior"
statement: |
  The two-coloured interior of Unit 1 Q5b ('a' and 'b' inside a '#' border), filled this
  time by a 4-connected boundary fill from (1, 1) with boundary '#' and fill '*'.
  Boundary fill stops only at the boundary (or a pixel already filled), so it repaints
  the 'b' pixels too, where flood fill would repaint only the 'a' ones. Only the filled
  pixels are marked.

      ########
      #aaabbb#
      #aaabbb#
      #aabbbb#
      #bbabbb#
      #bbbaab#
      ########
kind: boundary_fill
given:
  grid: ["########", "#aaabbb#", "#aaabbb#", "#aabbbb#", "#bbabbb#", "#bbbaab#", "########"]
  seed: [1, 1]
  connectivity: 4
  boundary: "#"
  fill: "*"
options: {grade_order: false}
marks: 3
