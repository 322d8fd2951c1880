"""Executors: where rollouts run (in this process, or in a local process pool)."""
