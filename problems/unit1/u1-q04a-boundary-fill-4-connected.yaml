id: u1-q04a-boundary-fill-4-connected
title: "Unit 1 Q4a: 4-connected boundary fill of a ring"
source: "Unit 1 Q4"
statement: |
  Explain Boundary Fill by applying it. The picture below is bounded by '#'; the inner
  block of '#' is a hole, and one interior pixel 'o' has another colour. Apply the
  4-connected boundary fill with fill colour '*' from the seed (1, 1): x is the column
  and y the row, counted from 0 at the top-left. The procedure colours a pixel that is
  neither the boundary nor the fill colour, then calls itself on the neighbours right
  (x+1, y), left (x-1, y), down (x, y+1), up (x, y-1), in that order.
  List the pixels in the order they are coloured (k, x, y), and give the filled pixels.

      ########
      #...o..#
      #.####.#
      #.#  #.#
      #.####.#
      #......#
      #......#
      ########
kind: boundary_fill
given:
  grid:
    - "########"
    - "#...o..#"
    - "#.####.#"
    - "#.#  #.#"
    - "#.####.#"
    - "#......#"
    - "#......#"
    - "########"
  seed: [1, 1]
  connectivity: 4
  boundary: "#"
  fill: "*"
marks: 5
