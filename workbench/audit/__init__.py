"""Regression audits: today's findings against a baseline (JSON, JUnit, HTML), and the
results history (SQLite)."""
