"""The F3L framework: learning structures (YAML), primitives, mixes, operations and the step loop."""
