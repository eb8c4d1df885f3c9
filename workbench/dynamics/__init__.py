"""Linear models of a flight condition, one builder over stacks of points (a single
condition is a stack of one): derivative conversion, transfer functions, closed loops
(``sas``) and step responses."""
