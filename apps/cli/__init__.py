"""The ``anypart`` command: one root app that adds each command group; each group's heavy imports happen
inside its commands, so ``anypart --help`` and the cluster commands need no torch.

    anypart serve | up | grasp | demo       the cluster and a request
    anypart resolve "TEXT"                  an instruction to object, part and task (no cluster)
    anypart tokens                          the deployments' bearer tokens (deploy/.env)
    anypart models | sim | bench | train | calibrate | robot    command groups (``anypart GROUP --help``)
"""
from __future__ import annotations

import typer

from anypart.cli import bench, calibrate, cluster, grasp, models, resolve, robot, sim, tokens, train

app = typer.Typer(add_completion=False, no_args_is_help=True,
                  help="AnyPart: open-vocabulary part-based grasping as a gRPC cluster.")
app.command()(cluster.serve)
app.command()(cluster.up)
app.command("grasp")(grasp.grasp_cmd)
app.command("resolve")(resolve.resolve_cmd)
app.command("tokens")(tokens.tokens_cmd)
app.command()(sim.demo)
app.add_typer(models.app, name="models")
app.add_typer(sim.app, name="sim")
app.add_typer(bench.app, name="bench")
app.add_typer(train.app, name="train")
app.add_typer(calibrate.app, name="calibrate")
app.add_typer(robot.app, name="robot")


def main() -> None:
    app()
