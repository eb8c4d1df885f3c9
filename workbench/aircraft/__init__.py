"""The aircraft file and what it describes: the schema and loader, the optional blocks
(controls, engines, speeds, limits, loops, state space), plausibility ranges, the ISA
atmosphere and the embedded database."""
