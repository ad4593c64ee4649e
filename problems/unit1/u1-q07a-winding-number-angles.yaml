id: u1-q07a-winding-number-angles
title: "Unit 1 Q7a: winding number by summing the angles the edges subtend"
source: "Unit 1 Q7"
statement: >-
  Calculate the winding number of the polygon A(0, 0), B(6, 0), C(6, 6), D(3, 2), E(0, 6)
  about the point P(1, 4) by summing the angles its edges subtend at P. For each edge AB,
  BC, CD, DE, EA (edges 1 to 5) give the signed angle in degrees from P→(start vertex) to
  P→(end vertex), counter-clockwise positive (between −180° and 180°). The winding number
  is the sum divided by 360°; state whether P is inside (non-zero winding number).
kind: winding_number
given:
  polygon: [[0, 0], [6, 0], [6, 6], [3, 2], [0, 6]]
  point: [1, 4]
options: {method: angles}
tolerance: {abs: 0.5}
marks: 4
