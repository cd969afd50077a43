"""The grasp service (``services/grasp``): scene preparation and grasp backends behind ``GraspService``."""
