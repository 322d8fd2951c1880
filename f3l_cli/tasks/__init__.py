"""Tasks (the thesis' PolicyPerformers): the protocol, the registry, and the built-in problems."""
