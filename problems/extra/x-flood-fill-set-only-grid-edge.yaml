id: x-flood-fill-set-only-grid-edge
title: "Hard case: flood fill of a region on the grid's edge, filled set only"
statement: |
  4-connected flood fill from the seed (0, 0) with fill colour '*'. The region of '.'
  runs along the top and left edges of the picture: neighbours outside the grid are
  skipped. Only the filled pixels are marked (any visit order is accepted); give the
  final picture or the list of filled pixels.

      ....o.
      .oo.o.
      .o..oo
      .o.o..
      oo.o..
kind: flood_fill
given:
  grid: ["....o.", ".oo.o.", ".o..oo", ".o.o..", "oo.o.."]
  seed: [0, 0]
  connectivity: 4
  fill: "*"
options: {grade_order: false}
marks: 3
