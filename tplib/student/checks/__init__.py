"""The checks of the students' answers, one module per group of questions: :mod:`.quad`
(Q1-Q4, Part 1's quad), :mod:`.passes` (Q5-Q8, the four passes), :mod:`.shading` (Q9, Q10,
Q12), :mod:`.shapes` (Q11, a density for a shape)."""
