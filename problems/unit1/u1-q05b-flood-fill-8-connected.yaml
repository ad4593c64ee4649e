id: u1-q05b-flood-fill-8-connected
title: "Unit 1 Q5b: 8-connected flood fill of a two-coloured interior"
source: "Unit 1 Q5"
statement: |
  Explain 8-connected Flood Fill, and how it differs from Boundary Fill. The region
  inside the '#' border has two colours, 'a' and 'b'. Apply the 8-connected flood fill
  from the seed (1, 1) (x the column, y the row, from 0 at the top-left) with fill
  colour '*'. The neighbours are tried right (x+1, y), left (x-1, y), down (x, y+1),
  up (x, y-1), then (x+1, y+1), (x-1, y+1), (x+1, y-1), (x-1, y-1). List the pixels in
  the order they are coloured (k, x, y), and give the filled pixels. Which pixels would
  a boundary fill with boundary '#' have coloured as well?

      ########
      #aaabbb#
      #aaabbb#
      #aabbbb#
      #bbabbb#
      #bbbaab#
      ########
kind: flood_fill
given:
  grid:
    - "########"
    - "#aaabbb#"
    - "#aaabbb#"
    - "#aabbbb#"
    - "#bbabbb#"
    - "#bbbaab#"
    - "########"
  seed: [1, 1]
  connectivity: 8
  fill: "*"
marks: 5
