"""Reports on runs: inspection, grid evaluation, learning curves, plots and HTML."""
