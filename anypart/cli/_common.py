"""What every command module shares: the console for progress and messages (stderr; results go to stdout)."""
from rich.console import Console

console = Console(stderr=True)
