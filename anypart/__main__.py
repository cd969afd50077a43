"""``python -m anypart``: the ``anypart`` command."""
from anypart.cli import main

main()
