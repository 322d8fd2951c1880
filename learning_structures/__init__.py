"""The shipped learning structures, installed as the data package `f3l_cli.learning_structures`
(pyproject.toml) so a wheel carries them; `f3l structures` lists them by name."""
