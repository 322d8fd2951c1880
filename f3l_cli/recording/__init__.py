"""Recording: MCAP files with JSON-schema channels that survive a killed writer."""
