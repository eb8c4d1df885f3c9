"""The modes of a linear model: eigenvalues identified as short period, phugoid, Dutch
roll, roll, spiral (over stacks), and the analysis of a condition (models, loops, modes)."""
