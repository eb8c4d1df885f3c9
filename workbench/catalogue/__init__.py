"""Requirements as data: the YAML records, their safe formulas, validated at load, and
the grading of metrics against them (status, Level, margin) over stacks of points."""
