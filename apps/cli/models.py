"""`anypart models`: the backends of each stage and their weights."""
from __future__ import annotations

import json
from typing import Optional

import typer
from rich.console import Console
from rich.table import Table

from anypart.cli._common import console

app = typer.Typer(no_args_is_help=True, help="Model backends and their weights.")


@app.command("list")
def models_list(as_json: bool = typer.Option(False, "--json")):
    """Every backend, its model id, and whether its weights are present here."""
    from anypart.cli.catalogue import catalogue

    rows = catalogue()
    if as_json:
        print(json.dumps(rows))
        return
    t = Table(title="AnyPart backends")
    # names and model ids are what users type: never cut (names whole on one line, ids folded, not elided)
    t.add_column("stage", no_wrap=True)
    t.add_column("name", no_wrap=True, min_width=max(len(r["name"]) for r in rows))
    t.add_column("model id", overflow="fold")
    t.add_column("weights", no_wrap=True)
    t.add_column("note", overflow="fold")
    for r in rows:
        t.add_row(r["stage"], r["name"], r["model_id"], "[green]present[/]" if r["weights_present"] else
                  "[yellow]missing[/]", r["summary"])
    Console().print(t)


@app.command("download")
def models_download(name: str, local_dir: Optional[str] = typer.Option(None)):
    """Fetch a backend's weights from its public source (needs internet)."""
    from anypart.cli.catalogue import download

    try:
        print(download(name, local_dir))
    except Exception as e:  # no internet here, an unknown name: say it plainly
        console.print(f"[red]download failed[/]: {type(e).__name__}: {e}")
        raise typer.Exit(1)
