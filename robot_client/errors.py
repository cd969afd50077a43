"""Typed robot errors: nothing moves when one is raised."""


class RobotError(Exception):
    """Base class."""


class InvalidTarget(RobotError):
    """A target contains NaN/inf or is not a rigid transform."""


class FrameNotFound(RobotError):
    """The kinematic model has no frame of that name."""


class NoSolution(RobotError):
    """IK found no configuration within the joint limits that reaches the target."""


class LimitViolation(RobotError):
    """A configuration or trajectory leaves the joint position, velocity, acceleration or jerk limits."""


class CollisionDetected(RobotError):
    """A trajectory would bring the robot into contact with the scene."""
