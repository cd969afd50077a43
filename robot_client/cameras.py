"""The camera seam, beside the robot seam: one interface for the simulated wrist camera and a RealSense.

A :class:`Camera` gives frames in the camera's own frame only: RGB, metric depth aligned to the colour image,
the colour intrinsics and a timestamp. Where the camera is (``T_base_cam``) is the robot's business: its joint
encoders, its kinematic model and its hand-eye calibration (``anypart.robot.calibration``), never the camera's
or the simulator's.

    cam = make_camera(SimCameraConfig(), world=world)              # the simulator's wrist camera
    cam = make_camera(RealSenseCameraConfig())                      # the first RealSense found
    cam = make_camera(RealSenseCameraConfig(playback_file="run.db3"))   # a recording, through the same code

Like the robots: a config dataclass per camera (one comment per field), a factory that imports each camera's
library only when that camera is made.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from anypart.geometry import Intrinsics
from anypart.robot.errors import RobotError


class CameraNotFound(RobotError):
    """No camera matches the configuration (none connected, another serial, a missing recording)."""


class Camera(Protocol):
    def capture(self) -> dict: ...  # rgb (H x W x 3 uint8), depth (H x W float32, m, aligned to rgb, 0 = none),
    #                                  K (Intrinsics of rgb), timestamp_s (the device's clock, s), frame_number

    def close(self) -> None: ...


@dataclass
class SimCameraConfig:
    type: str = "sim"


@dataclass
class RealSenseCameraConfig:
    type: str = "realsense"
    serial: str = ""  # the device's serial number ("": the first one connected)
    width: int = 640  # colour and depth stream size, px (the D435 streams 640 x 480 and 1280 x 720 both)
    height: int = 480
    fps: int = 30  # frames per second of both streams
    playback_file: str = ""  # read this recording (librealsense's rosbag2 .db3) instead of a device
    warmup_frames: int = 30  # frames dropped after start while auto-exposure settles (0 for a recording)
    spatial_filter: bool = False  # the SDK's edge-preserving spatial filter on depth
    temporal_filter: bool = False  # the SDK's temporal filter (averages over frames: hold the camera still)
    hole_filling: bool = False  # the SDK's hole filling (invents depth at holes: off for grasping by default)
    timeout_ms: int = 5000  # waiting for one frame set, ms

    def validate(self) -> "RealSenseCameraConfig":
        if self.width <= 0 or self.height <= 0 or self.fps <= 0:
            raise ValueError("width, height and fps must be positive")
        if self.warmup_frames < 0 or self.timeout_ms <= 0:
            raise ValueError("warmup_frames must be >= 0 and timeout_ms > 0")
        return self


class SimCamera:
    """The simulated wrist camera (:class:`anypart.robot.sim.SimWorld`): rendered at the simulator's true
    mount; the frame carries no pose. ``labels`` (body and link per pixel) ride along for judging and
    ground-truth masks only."""

    def __init__(self, world):
        self.world = world

    def capture(self) -> dict:
        f = self.world.capture()
        return {"rgb": f["rgb"], "depth": f["depth"], "K": f["K"], "timestamp_s": time.monotonic(),
                "labels": {"body": f["body"], "link": f["link"]}}

    def close(self) -> None:
        pass


class RealSenseCamera:
    """An Intel RealSense (D400) through pyrealsense2 (``pip install anypart[realsense]``): depth aligned to
    colour by the SDK, the colour stream's intrinsics and the depth scale read from the device, optional SDK
    filters. With ``playback_file`` the same pipeline reads a recording (not in real time: every frame)."""

    def __init__(self, config: RealSenseCameraConfig):
        import os

        self.config = config.validate()
        if config.playback_file and not os.path.isfile(config.playback_file):  # before the SDK: nothing to play
            raise CameraNotFound(f"no RealSense recording at {config.playback_file!r}")
        try:
            import pyrealsense2 as rs
        except ModuleNotFoundError as e:
            raise CameraNotFound("pyrealsense2 is not installed (pip install anypart[realsense])") from e
        except ImportError as e:  # installed, but a system library it links is missing (libusb-1.0)
            raise CameraNotFound(f"pyrealsense2 does not load: {e}") from e
        self.rs = rs
        cfg = rs.config()
        if config.playback_file:
            cfg.enable_device_from_file(config.playback_file, repeat_playback=False)
        else:
            devices = [d.get_info(rs.camera_info.serial_number) for d in rs.context().query_devices()]
            if not devices:
                raise CameraNotFound("no RealSense camera is connected (looked for any device on USB; "
                                     "check the cable, `rs-enumerate-devices`, and udev rules)")
            if config.serial and config.serial not in devices:
                raise CameraNotFound(f"no RealSense with serial {config.serial!r} (connected: {', '.join(devices)})")
            if config.serial:
                cfg.enable_device(config.serial)
            cfg.enable_stream(rs.stream.depth, config.width, config.height, rs.format.z16, config.fps)
            cfg.enable_stream(rs.stream.color, config.width, config.height, rs.format.rgb8, config.fps)
        self.pipeline = rs.pipeline()  # one path for a device and a recording: the SDK's pipeline
        try:
            device = self.pipeline.start(cfg).get_device()
        except RuntimeError as e:
            raise CameraNotFound(f"the RealSense pipeline did not start: {e}") from None
        self._last_frame = -1  # the colour frame number last returned
        self._playback = device.as_playback() if config.playback_file else None
        if self._playback is not None:
            # every recorded set, as fast as they are read, from the start (playing began in real time at
            # start: the SDK may still lose the very first set on a busy machine)
            import datetime

            self._playback.pause()
            self._playback.set_real_time(False)
            self._playback.seek(datetime.timedelta(0))
            self._playback.resume()
        self.depth_scale_m = float(device.first_depth_sensor().get_depth_scale())  # metres per depth unit
        self.align = rs.align(rs.stream.color)
        self.filters = [f for f, on in ((rs.spatial_filter(), config.spatial_filter),
                                        (rs.temporal_filter(), config.temporal_filter),
                                        (rs.hole_filling_filter(), config.hole_filling)) if on]
        for _ in range(0 if config.playback_file else config.warmup_frames):
            self.pipeline.wait_for_frames(config.timeout_ms)

    def capture(self) -> dict:
        rs = self.rs
        t_end = time.monotonic() + self.config.timeout_ms / 1000.0
        while True:  # in short waits, so that a recording's end is told at once rather than after the timeout
            ok, frames = self.pipeline.try_wait_for_frames(100)
            if ok:
                depth, color = frames.get_depth_frame(), frames.get_color_frame()
                if depth and color:
                    n = color.get_frame_number()
                    # a recording may deliver a set twice (its start, replayed from the beginning): each recorded
                    # set once, in order, by the colour frame's number (a camera numbers its depth and colour
                    # frames apart: their pairing is the SDK's)
                    if self._playback is None or n > self._last_frame:
                        break
            elif self._playback is not None and self._playback.current_status() == rs.playback_status.stopped:
                raise CameraNotFound(f"the recording {self.config.playback_file!r} has ended")
            if time.monotonic() > t_end:
                raise CameraNotFound(f"no frame from the RealSense within {self.config.timeout_ms} ms")
        self._last_frame = n
        frames = self.align.process(frames)
        depth, color = frames.get_depth_frame(), frames.get_color_frame()
        if not depth or not color:
            raise CameraNotFound("the frame set lacks depth or colour")
        for f in self.filters:
            depth = f.process(depth)
        intr = color.profile.as_video_stream_profile().intrinsics
        if intr.model not in (rs.distortion.none, rs.distortion.brown_conrady, rs.distortion.inverse_brown_conrady) \
                or any(abs(c) > 1e-6 for c in intr.coeffs):
            # the D400 colour stream is undistorted in practice (coefficients 0); anything else would need
            # undistorting before a pinhole model holds
            raise CameraNotFound(f"colour stream with lens distortion {list(intr.coeffs)}: not supported yet")
        rgb = np.asanyarray(color.get_data()).copy()
        z = np.asanyarray(depth.get_data()).astype(np.float32) * np.float32(self.depth_scale_m)
        return {"rgb": rgb, "depth": z, "K": Intrinsics(intr.fx, intr.fy, intr.ppx, intr.ppy),
                "timestamp_s": color.get_timestamp() / 1000.0, "frame_number": int(n)}

    def close(self) -> None:
        try:
            self.pipeline.stop()
        except RuntimeError:
            pass


def make_camera(config, world=None) -> Camera:
    """A camera from its config; ``world``: the simulator, for ``SimCameraConfig``."""
    if config.type == "sim":
        if world is None:
            raise ValueError("the simulated camera needs the simulated world")
        return SimCamera(world)
    if config.type == "realsense":
        return RealSenseCamera(config)
    raise ValueError(f"unknown camera type {config.type!r} (sim, realsense)")


def record_frames_for_playback(path: str, frames: list[dict], fps: int = 30) -> None:
    """Write frames (rgb, depth in metres, K) as a librealsense recording (rosbag2 .db3) through a software
    device: what :class:`RealSenseCamera` with ``playback_file`` reads back (tests, and replaying a simulated
    run through the real camera's code)."""
    import pyrealsense2 as rs

    if not path.endswith(".db3"):
        raise ValueError("librealsense 2.5x writes rosbag2: the file name must end in .db3")
    h, w = frames[0]["rgb"].shape[:2]
    K = frames[0]["K"]
    dev = rs.software_device()
    depth_s, color_s = dev.add_sensor("Depth"), dev.add_sensor("Color")
    intr = rs.intrinsics()
    intr.width, intr.height, intr.ppx, intr.ppy, intr.fx, intr.fy = w, h, K.cx, K.cy, K.fx, K.fy
    intr.model, intr.coeffs = rs.distortion.none, [0.0] * 5
    profiles = []
    for sensor, kind, fmt, bpp, uid in ((depth_s, rs.stream.depth, rs.format.z16, 2, 0),
                                        (color_s, rs.stream.color, rs.format.rgb8, 3, 1)):
        vs = rs.video_stream()
        vs.type, vs.index, vs.uid, vs.width, vs.height, vs.fps, vs.bpp, vs.fmt = kind, 0, uid, w, h, fps, bpp, fmt
        vs.intrinsics = intr
        profiles.append(sensor.add_video_stream(vs))
    depth_s.add_read_only_option(rs.option.depth_units, 0.001)
    ex = rs.extrinsics()
    ex.rotation, ex.translation = [1, 0, 0, 0, 1, 0, 0, 0, 1], [0, 0, 0]
    profiles[0].register_extrinsics_to(profiles[1], ex)
    recorder = rs.recorder(path, dev)
    q = rs.frame_queue(len(frames) * 2 + 2)
    for sensor, prof in zip((depth_s, color_s), profiles):
        sensor.open(prof)
        sensor.start(q)
    for i, fr in enumerate(frames):
        d = np.clip(np.round(fr["depth"] * 1000.0), 0, 65535).astype(np.uint16)
        for sensor, prof, arr, bpp in ((depth_s, profiles[0], d, 2), (color_s, profiles[1], fr["rgb"], 3)):
            f = rs.software_video_frame()
            f.pixels, f.bpp, f.stride = np.ascontiguousarray(arr), bpp, w * bpp
            f.timestamp, f.domain, f.frame_number = i * 1000.0 / fps, rs.timestamp_domain.hardware_clock, i
            f.profile = prof.as_video_stream_profile()
            if sensor is depth_s:
                f.depth_units = 0.001
            sensor.on_video_frame(f)
        time.sleep(0.03)
    for sensor in (depth_s, color_s):
        sensor.stop()
        sensor.close()
    del recorder
