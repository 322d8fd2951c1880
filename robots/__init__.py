"""The DARwIn-OP models, installed as the data package `f3l_cli.robots` (pyproject.toml) so a wheel
carries them; `make_urdf.py` and `make_mjcf.py` write them from `darwin_op_facts.yaml`."""
