"""The results document of an aircraft (JSON): conditions, modes, metrics, findings, the
loops' summaries and gain studies."""
