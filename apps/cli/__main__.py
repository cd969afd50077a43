from anypart.cli import main

main()
