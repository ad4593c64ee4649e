id: x-boundary-fill-4x4-gfg-order
title: "Hard case: boundary fill visit order on a 4x4 interior (GeeksforGeeks order)"
statement: |
  The same 4x4 interior (boundary '9', fill '*', seed (2, 2)), with the neighbours tried
  right (x+1, y), down (x, y+1), left (x-1, y), up (x, y-1), as in GeeksforGeeks'
  boundaryFill4. List the pixels in the order they are coloured.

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
options: {order: gfg}
marks: 4
