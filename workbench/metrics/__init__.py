"""What the requirements grade, computed from the models and modes: modal metrics, roll
performance, manoeuvring (stick force, n_alpha), engine-out trim and minimum control speeds."""
