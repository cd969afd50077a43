"""`anypart resolve "TEXT"`: an instruction resolved to object, part and task, without a cluster."""
from __future__ import annotations

import json
from typing import Optional

import typer
from rich.console import Console


def resolve_cmd(
    text: str = typer.Argument(..., help='what a person would say: "pour from the red jug", "the mug by its handle"'),
    objects: Optional[str] = typer.Option(None, help='the objects in view, comma-separated ("red mug, blue cup"): '
                                                     "a phrase that fits several is an error naming them"),
    backend: str = typer.Option("rules", help="rules (no model), encoder (MiniLM), hf-lm (a language model)"),
    model_id: Optional[str] = typer.Option(None, help="hf-lm: the Hugging Face id or a local folder"),
    as_json: bool = typer.Option(False, "--json", help="one JSON object: the resolution, or the error"),
):
    """Resolve an instruction alone: object, part (and the parts to try after it), task, qualifiers, confidence, why."""
    from anypart.errors import AnyPartError
    from anypart.instructions import AmbiguousInstruction, resolve

    names = [o.strip() for o in objects.split(",") if o.strip()] if objects else None
    opts = {"model_id": model_id} if model_id else {}
    try:
        res = resolve(text, names, backend=backend, **opts)
    except AnyPartError as e:
        out = {"error": e.code.name, "message": e.message}
        if isinstance(e, AmbiguousInstruction):
            out["candidates"] = e.candidates
        if as_json:
            print(json.dumps(out))
        else:
            Console(stderr=True).print(f"[red]{e.code.name}[/red]: {e.message}")
        raise typer.Exit(2)
    if as_json:
        print(json.dumps(res.as_dict()))
        return
    c = Console()
    c.print(f"object [bold]{res.object}[/bold]   part [bold]{res.part}[/bold]"
            + (f"   task {res.task}" if res.task else "") + (f"   qualifiers {', '.join(res.qualifiers)}" if res.qualifiers else ""))
    c.print(f"why: {res.rule}   confidence {res.confidence:.2f}   (backend {res.backend})")
