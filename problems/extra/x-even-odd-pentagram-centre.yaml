id: x-even-odd-pentagram-centre
title: "Hard case: even-odd test at the centre of a pentagram (outside)"
statement: >-
  Even-odd test for the centre P(6, 4) of the pentagram (13, 6), (-1, 6), (12, 0), (6, 9),
  (0, 0): the ray towards +x crosses two edges, so the even-odd rule says outside, while the
  winding number is 2 (inside under the non-zero rule).
kind: even_odd_test
given:
  polygon: [[13, 6], [-1, 6], [12, 0], [6, 9], [0, 0]]
  point: [6, 4]
marks: 3
