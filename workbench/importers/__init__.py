"""Other sources of aircraft files: JSBSim models trimmed and linearized."""
