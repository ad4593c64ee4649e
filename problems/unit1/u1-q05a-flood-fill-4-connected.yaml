id: u1-q05a-flood-fill-4-connected
title: "Unit 1 Q5a: 4-connected flood fill of the 2-coloured region"
source: "Unit 1 Q5"
statement: |
  Explain Flood Fill by applying it. Each digit below is a pixel's colour. Apply the
  4-connected flood fill from the seed (4, 4) (x the column, y the row, from 0 at the
  top-left), replacing the seed's colour 2 with the fill colour 3. The procedure colours
  a pixel that still has the seed's original colour, then calls itself on the neighbours
  right (x+1, y), left (x-1, y), down (x, y+1), up (x, y-1), in that order. List the
  pixels in the order they are coloured (k, x, y), and give the filled pixels.

      11111111
      11111100
      10011011
      12222010
      11122010
      11122220
      11111211
      11111221
kind: flood_fill
given:
  grid:
    - "11111111"
    - "11111100"
    - "10011011"
    - "12222010"
    - "11122010"
    - "11122220"
    - "11111211"
    - "11111221"
  seed: [4, 4]
  connectivity: 4
  fill: "3"
marks: 5
