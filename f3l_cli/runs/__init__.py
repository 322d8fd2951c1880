"""Run directories: the source of truth for a run, its resume and its reports."""
