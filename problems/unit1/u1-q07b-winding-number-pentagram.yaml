id: u1-q07b-winding-number-pentagram
title: "Unit 1 Q7b: winding number at the centre of a pentagram"
source: "Unit 1 Q7"
statement: >-
  Calculate the winding number of the self-intersecting pentagram A(13, 6), B(-1, 6),
  C(12, 0), D(6, 9), E(0, 0) about its centre P(6, 4). Draw a ray from P towards +x; for
  each edge AB, BC, CD, DE, EA (edges 1 to 5) give its contribution: +1 when it crosses
  the ray going up, -1 going down, 0 when it does not cross (half-open rule: exactly one
  endpoint has y > 4, the crossing at x > 6). Sum them and state whether P is inside under
  the non-zero winding rule. (The even-odd rule says outside here: the count is even.)
kind: winding_number
given:
  polygon: [[13, 6], [-1, 6], [12, 0], [6, 9], [0, 0]]
  point: [6, 4]
options: {method: crossings}
marks: 4
