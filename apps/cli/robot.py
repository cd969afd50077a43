"""`anypart robot run` and `anypart robot replay`: one runner for the real cell and the simulator."""
from __future__ import annotations

import json
from typing import Optional

import typer

from anypart.cli._common import console

app = typer.Typer(no_args_is_help=True, help="Run the robot: a real cell (franky, RealSense) or the simulator.")

SCENES = {  # simulated scenes for --robot sim: (object name, x m, y m, yaw deg)
    "demo": [("blue mug", 0.5, 0.0, 30.0), ("green bottle", 0.52, -0.2, 0.0)],
}


def _sim_cell(scene: str, seed: int):
    import numpy as np

    from anypart.robot.cameras import SimCamera
    from anypart.robot.objects import load_library
    from anypart.robot.robot import SimRobot
    from anypart.robot.sim import SimWorld
    from anypart.robot.trial_specs import TrialSpec, place_objects

    if scene not in SCENES:
        raise typer.BadParameter(f"unknown scene {scene!r} (known: {', '.join(SCENES)})", param_hint="--scene")
    lib = {o.name: o for o in load_library()}
    world = SimWorld(seed=seed)
    spec = TrialSpec(scene, "multi", [(n, x, y, float(np.radians(yaw))) for n, x, y, yaw in SCENES[scene]],
                     SCENES[scene][0][0], "", seed)
    place_objects(world, spec, lib)
    return world, SimRobot(world), SimCamera(world)


@app.command("run")
def run_cmd(prompt: str = typer.Argument(..., help='what to grasp: "red mug, handle" or an instruction'),
            camera: str = typer.Option("sim", help="sim or realsense"),
            robot: str = typer.Option("sim", help="sim or franky"),
            scene: str = typer.Option("demo", help="with --robot sim: the simulated scene"),
            config: Optional[str] = typer.Option(None, help="a cell config (JSON of anypart.robot.runner.CellConfig: "
                                                          "workspace box, dynamics factor, views, table height)"),
            hand_eye: Optional[str] = typer.Option(None, help="T_hand_cam from `anypart calibrate hand-eye --out`"),
            dry_run: bool = typer.Option(False, "--dry-run", help="observe and plan, write the 3D view, move no further"),
            record: Optional[str] = typer.Option(None, help="keep every frame, joint state, request, response and "
                                                          "decision in this folder (`anypart robot replay` reads it)"),
            server: Optional[str] = typer.Option(None, help="a running cluster (default: start a local one)"),
            host: str = typer.Option("", help="with --robot franky: the Panda's FCI address"),
            serial: str = typer.Option("", help="with --camera realsense: the camera's serial ('': the first)"),
            seed: int = typer.Option(0, help="with --robot sim: the simulator's seed"),
            out_dir: str = typer.Option("out/robot", help="where the 3D view goes without --record"),
            as_json: bool = typer.Option(False, "--json")):
    """Observe from the configured views (each reached by a checked trajectory), ask the cluster, plan and check
    a grasp against the robot's own world model, execute it (not with --dry-run) and verify the hold by the
    hand's opening."""
    from dataclasses import asdict

    from anypart.client import AnyPartClient
    from anypart.robot.calibration import load_hand_eye
    from anypart.robot.runner import CellConfig, CellRunner, Recorder

    if (camera == "sim") != (robot == "sim"):
        raise typer.BadParameter("the simulated camera belongs to the simulated robot: --camera sim --robot sim, "
                                 "or a real camera and robot")
    from anypart.robot.errors import RobotError

    try:
        cfg = CellConfig.load(config)
        T_hand_cam = load_hand_eye(hand_eye) if hand_eye else None
    except (ValueError, OSError, RobotError) as e:  # CalibrationError among them
        raise typer.BadParameter(str(e)) from e
    if robot != "sim" and cfg.table_height_m is None:
        raise typer.BadParameter("a real cell's config must give table_height_m (the support plane's height in the "
                                 "base frame, m): the views' paths are checked against it", param_hint="--config")
    world = None
    if robot == "sim":
        world, rob, cam = _sim_cell(scene, seed)
    elif robot == "franky" and camera == "realsense":
        from anypart.robot.cameras import RealSenseCameraConfig, make_camera
        from anypart.robot.robot import FrankyRobotConfig, make_robot

        cam = make_camera(RealSenseCameraConfig(serial=serial))
        rob = make_robot(FrankyRobotConfig(host=host, dynamics_factor=cfg.dynamics_factor))
    else:
        raise typer.BadParameter(f"unknown robot / camera {robot!r} / {camera!r} (sim / sim, franky / realsense)")
    cluster = None
    try:
        if server is None:
            from anypart.cluster.launcher import LocalCluster

            console.print("starting the local cluster ...")
            cluster = LocalCluster(port=0, ephemeral=True, env={"HF_HUB_OFFLINE": "1"}).start()
            server = cluster.address
        recorder = Recorder(record) if record else None
        with AnyPartClient(server, timeout_s=cfg.timeout_s) as client:
            result = CellRunner(rob, cam, client, cfg, T_hand_cam, recorder, out_dir).run(prompt, dry_run=dry_run)
    finally:
        if cluster is not None:
            cluster.stop()
        cam.close()
        if world is not None:
            world.close()
    doc = asdict(result)
    if as_json:
        print(json.dumps(doc))
    else:
        console.print(f"{result.prompt!r}: {result.outcome}"
                      + (f" (grasp #{result.chosen})" if result.chosen is not None else "")
                      + (f"; {result.error}" if result.error else ""))
        for s in result.views_skipped:
            console.print(f"  view {s['view']} skipped: {s['why']}")
        if result.view3d:
            console.print(f"  3D view: {result.view3d}")
        if record:
            console.print(f"  recorded in {record}")


@app.command("replay")
def replay_cmd(directory: str = typer.Argument(..., help="a folder `anypart robot run --record` wrote"),
               server: Optional[str] = typer.Option(None, help="a running cluster (default: start a local one)"),
               as_json: bool = typer.Option(False, "--json")):
    """Perception and planning again on a recording (nothing moves); says where the decisions differ."""
    from anypart.client import AnyPartClient
    from anypart.robot.runner import replay

    cluster = None
    try:
        if server is None:
            from anypart.cluster.launcher import LocalCluster

            cluster = LocalCluster(port=0, ephemeral=True, env={"HF_HUB_OFFLINE": "1"}).start()
            server = cluster.address
        with AnyPartClient(server, timeout_s=120) as client:
            out = replay(directory, client)
    except (ValueError, OSError, KeyError) as e:
        raise typer.BadParameter(f"{directory}: {e}") from e
    finally:
        if cluster is not None:
            cluster.stop()
    if as_json:
        print(json.dumps(out))
    else:
        console.print("the same grasp choice" if out["same_choice"] else "differences: " + "; ".join(out["differences"]))
    if not out["same_choice"]:
        raise typer.Exit(1)
