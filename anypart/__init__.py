"""AnyPart: open-vocabulary part-based grasping as a gRPC microservice cluster.

Sub-packages (one importable package across the repository's folders):

- ``anypart.v1``: generated protocol code (``make proto``), never edited.
- ``anypart.serving``: the serving kit every server uses.
- ``anypart.detector`` (``services/detector``), ``anypart.segmenter`` (``services/segmenter``),
  ``anypart.grasp`` (``services/grasp``), ``anypart.orchestrator`` (``services/orchestrator``).
- ``anypart.robot`` (``robot_client``): kinematics, motion, simulation, trials.
- ``anypart.client``: the Python SDK for robots (no torch).
"""

__version__ = "0.1.0"
