"""`anypart calibrate hand-eye`: the wrist camera's mount on the hand, from a ChArUco board."""
from __future__ import annotations

import json
import sys
import time

import typer

from anypart.cli._common import console

app = typer.Typer(no_args_is_help=True, help="Calibrate the cell (hand-eye).")


def _floats(text: str, n: int, name: str) -> list[float]:
    try:
        vals = [float(v) for v in text.split(",")]
    except ValueError:
        vals = []
    if len(vals) != n:
        raise typer.BadParameter(f"{name} takes {n} comma-separated numbers, got {text!r}")
    return vals


@app.command("hand-eye")
def hand_eye(sim: bool = typer.Option(False, "--sim", help="calibrate the simulated cell (its true mount judges)"),
             seeds: int = typer.Option(1, help="with --sim: simulated cells 0..N-1 (board place, views, mount direction)"),
             mount_error_mm: float = typer.Option(0.0, help="with --sim: the true mount's offset from the nominal one, mm"),
             mount_error_deg: float = typer.Option(0.0, help="with --sim: ... and its turn, degrees"),
             views: int = typer.Option(16, help="views planned around the board"),
             method: str = typer.Option("PARK", help="calibrateHandEye's method: TSAI, PARK, HORAUD, ANDREFF, DANIILIDIS"),
             refine: bool = typer.Option(True, help="refine on every corner's reprojection after the closed form"),
             out: str = typer.Option("", help="write T_hand_cam here (JSON; the trials' --hand-eye reads it)"),
             host: str = typer.Option("", help="the real Panda's FCI address (franky)"),
             serial: str = typer.Option("", help="the RealSense's serial number ('': the first connected)"),
             board_center: str = typer.Option("0.5,0,0", help="where the board lies, base frame, m: x,y,z"),
             as_json: bool = typer.Option(False, "--json")):
    """Eye-in-hand calibration: the arm reaches planned, checked views of a ChArUco board (the default board of
    anypart.robot.calibration.CharucoBoardSpec: 7 x 5 squares of 30 mm, 22 mm DICT_5X5 markers), OpenCV's
    calibrateHandEye and a refinement on every corner give T_hand_cam with its residuals. With --sim each
    estimate is judged against the simulator's true mount (translation_error_mm, rotation_error_deg)."""
    import numpy as np

    from anypart.cli.sim import _code_version
    from anypart.robot.calibration import CalibrationError, SimCell, ViewPlanConfig, calibrate, errors_against

    vcfg = ViewPlanConfig(n_views=views)
    command = "anypart calibrate hand-eye " + " ".join(sys.argv[3:]) if len(sys.argv) > 3 else "anypart calibrate hand-eye"
    if not sim:
        if not host:
            raise typer.BadParameter("a real cell needs --host (the Panda's FCI address); or run --sim")
        from anypart.robot.cameras import RealSenseCameraConfig, make_camera
        from anypart.robot.robot import FrankyRobotConfig, make_robot

        camera = make_camera(RealSenseCameraConfig(serial=serial))
        try:
            cell = _RealCell(make_robot(FrankyRobotConfig(host=host)), camera, np.array(_floats(board_center, 3, "--board-center")))
            result = calibrate(cell, views=vcfg, method=method, refine=refine)
        except CalibrationError as e:  # refused: why, and the residuals when there is a solution
            print(json.dumps({"error": str(e), "residuals": getattr(e.result, "residuals", None),
                              "skipped": getattr(e.result, "skipped", None)}))
            raise typer.Exit(1)
        finally:
            camera.close()
        if out:
            result.save(out)
        doc = {"command": command, "code": _code_version(), **result.to_json()}
        print(json.dumps(doc) if as_json else json.dumps(doc, indent=1))
        return
    runs, first = [], None
    for seed in range(seeds):
        t0 = time.perf_counter()
        # each seed its own board place, views and mount direction (seed 0: the trials' --mount-error direction)
        cell = SimCell(seed=seed, mount_error_mm=mount_error_mm, mount_error_deg=mount_error_deg, mount_seed=seed)
        try:
            result = calibrate(cell, views=vcfg, method=method, seed=seed, refine=refine)
            err = errors_against(result.T_hand_cam, cell.T_hand_cam_true)
            runs.append({"seed": seed, **{k: round(v, 4) for k, v in err.items()}, "n_views": result.n_views,
                         "residuals": {k: round(v, 4) for k, v in result.residuals.items()},
                         "skipped": result.skipped, "seconds": round(time.perf_counter() - t0, 1)})
            first = first or result
        except CalibrationError as e:
            runs.append({"seed": seed, "error": str(e)}
                        | ({"residuals": e.result.residuals} if getattr(e, "result", None) is not None else {}))
        finally:
            cell.close()
        if not as_json:
            console.print(f"seed {seed}: " + (f"{runs[-1]['translation_error_mm']:.2f} mm, "
                                               f"{runs[-1]['rotation_error_deg']:.3f} deg, {runs[-1]['n_views']} views"
                                               if "error" not in runs[-1] else runs[-1]["error"]))
    ok = [r for r in runs if "error" not in r]
    summary = {"seeds": seeds, "calibrated": len(ok),
               "translation_error_mm_max": max((r["translation_error_mm"] for r in ok), default=None),
               "translation_error_mm_mean": round(float(np.mean([r["translation_error_mm"] for r in ok])), 4) if ok else None,
               "rotation_error_deg_max": max((r["rotation_error_deg"] for r in ok), default=None),
               "rotation_error_deg_mean": round(float(np.mean([r["rotation_error_deg"] for r in ok])), 4) if ok else None}
    doc = {"command": command, "code": _code_version(), "method": method + ("+refined" if refine else ""),
           "mount_error_mm": mount_error_mm, "mount_error_deg": mount_error_deg, "views_planned": views,
           "summary": summary, "runs": runs}
    if ok:
        doc.update({k: ok[0][k] for k in ("translation_error_mm", "rotation_error_deg")} if seeds == 1 else {})
    if out and first is not None:
        first.save(out)
    print(json.dumps(doc) if as_json else json.dumps(summary, indent=1))
    if len(ok) < seeds:
        raise typer.Exit(1)


class _RealCell:
    """A real cell for :func:`anypart.robot.calibration.calibrate`: the Panda, the wrist RealSense and where
    the operator laid the board (a rough centre is enough: it only aims the views)."""

    def __init__(self, robot, camera, board_center_m, plane_z_m: float = 0.0):
        import numpy as np

        from anypart.robot.camera import default_T_hand_cam

        self.robot, self.camera = robot, camera
        self.board_center_m = np.asarray(board_center_m, float)
        self.board_normal = np.array([0.0, 0.0, 1.0])
        self.plane_z_m = plane_z_m
        self.T_hand_cam_nominal = default_T_hand_cam()
