"""coactive's Python API: task files as coactive_msgs/Scene messages (coactive.tasks) and thin clients of the
planner, learner and marker server services (coactive.clients). The services' own checks apply: every response carries a
coactive_msgs/Status, which the clients turn into a CoactiveError when it is not OK."""
from coactive.clients import CoactiveError, Learner, Markers, Planner
from coactive.tasks import TaskError, load_task, scene_from_dict

__all__ = ['CoactiveError', 'Learner', 'Markers', 'Planner', 'TaskError', 'load_task', 'scene_from_dict']
