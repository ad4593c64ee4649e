id: u1-q13b-bresenham-20-10-30-18
title: "Unit 1 Q13b: Bresenham line (20,10) to (30,18)"
source: "Unit 1 Q13b"
statement: "Bresenham: calculate the points between the starting coordinates (20, 10) and ending coordinates (30, 18)."
# Hearn & Baker's own worked example.
kind: bresenham_line
given: {start: [20, 10], end: [30, 18]}
marks: 3
