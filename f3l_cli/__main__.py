"""`python -m f3l_cli`: the `f3l` command, for environments without its console script."""

from f3l_cli.cli import main

main()
