id: x-winding-ray-through-vertex-cancels
title: "Hard case: winding number when the ray passes through a vertex (the +1 and -1 cancel)"
statement: >-
  Winding number of the triangle (0, 0), (4, 2), (0, 4) about P(-1, 2), by ray crossings.
  The ray towards +x passes through the vertex (4, 2): edge 1 ends there (not above the ray,
  not counted), edge 2 starts there and goes up (+1), and edge 3 crosses going down (-1),
  so the winding number is 0: outside.
kind: winding_number
given:
  polygon: [[0, 0], [4, 2], [0, 4]]
  point: [-1, 2]
marks: 3
