id: x-boundary-fill-4x4-hb-order
title: "Hard case: boundary fill visit order on a 4x4 interior (Hearn & Baker order)"
statement: |
  4-connected boundary fill of the open 4x4 interior below (boundary '9', fill '*') from
  the seed (2, 2), neighbours tried right, left, down, up (Hearn & Baker). On a 4x4
  interior this order and GeeksforGeeks' right, down, left, up colour the pixels in
  different orders (on 3x3 they coincide). List the pixels in the order they are coloured.

      999999
      900009
      900009
      900009
      900009
      999999
kind: boundary_fill
given:
  grid: ["999999", "900009", "900009", "900009", "900009", "999999"]
  seed: [2, 2]
  boundary: "9"
  fill: "*"
options: {order: hb}
marks: 4
