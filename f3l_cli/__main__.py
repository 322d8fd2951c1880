from f3l_cli.cli import main

main()
