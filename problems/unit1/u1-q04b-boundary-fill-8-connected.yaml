id: u1-q04b-boundary-fill-8-connected
title: "Unit 1 Q4b: 8-connected boundary fill through a diagonal gap"
source: "Unit 1 Q4"
statement: |
  Explain the difference between 4-connected and 8-connected boundary fill. In the
  picture below the boundary is '#' and the two 2x2 pockets of '.' touch only at a
  corner, (3, 3) and (4, 4). Apply the 8-connected boundary fill with fill colour '*'
  from the seed (2, 2) (x the column, y the row, from 0 at the top-left). The
  neighbours are tried right (x+1, y), left (x-1, y), down (x, y+1), up (x, y-1), then
  (x+1, y+1), (x-1, y+1), (x+1, y-1), (x-1, y-1). List the pixels in the order they are
  coloured (k, x, y) and give the filled pixels. Which of them would a 4-connected fill
  leave unfilled?

      .......
      .####..
      .#..#..
      .#..###
      .###..#
      ...#..#
      ...####
kind: boundary_fill
given:
  grid:
    - "......."
    - ".####.."
    - ".#..#.."
    - ".#..###"
    - ".###..#"
    - "...#..#"
    - "...####"
  seed: [2, 2]
  connectivity: 8
  boundary: "#"
  fill: "*"
marks: 5
