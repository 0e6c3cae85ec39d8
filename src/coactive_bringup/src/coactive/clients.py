"""Thin clients of planner_node (/coactive_planner/...), learner_node (/coactive_learner/...) and the marker server
(/coactive_markers/...): one method per
service, the request fields as keyword arguments, the response returned as it is. A response whose status is not
OK raises CoactiveError carrying the status code's name and the node's message (PLANNING_FAILED included: pass
allow_partial=True to sample() to keep what was found)."""
import rospy
from coactive_msgs.msg import Status
from coactive_msgs.srv import (CorrectWaypoint, CorrectWaypointRequest, GetWeights, RankTrajectories,
                               SampleTrajectories, SetScene, SubmitFeedback)

STATUS_NAMES = {getattr(Status, n): n for n in dir(Status) if n.isupper() and isinstance(getattr(Status, n), int)}


class CoactiveError(RuntimeError):
    """A service answered with a non-OK coactive_msgs/Status."""

    def __init__(self, service, status):
        self.service, self.code, self.message = service, status.code, status.message
        super().__init__('%s: %s: %s' % (service, STATUS_NAMES.get(status.code, status.code), status.message))


def _call(proxy, request, ok_codes=(Status.OK,)):
    response = proxy(request)
    if response.status.code not in ok_codes:
        raise CoactiveError(proxy.resolved_name, response.status)
    return response


class _Client(object):
    def __init__(self, namespace, services, timeout):
        self._proxies = {}
        for name, srv in services.items():
            full = '%s/%s' % (namespace.rstrip('/'), name)
            rospy.wait_for_service(full, timeout=timeout)
            self._proxies[name] = rospy.ServiceProxy(full, srv)


class Planner(_Client):
    """planner_node's sample_trajectories and correct_waypoint."""

    def __init__(self, namespace='/coactive_planner', timeout=60.0):
        super().__init__(namespace, {'sample_trajectories': SampleTrajectories, 'correct_waypoint': CorrectWaypoint},
                         timeout)

    def sample(self, scene, count=30, seed=1, time_budget=0.0, num_waypoints=0, allow_partial=False):
        """Candidate trajectories (coactive_msgs/Trajectory) for `scene`."""
        ok = (Status.OK, Status.PLANNING_FAILED) if allow_partial else (Status.OK,)
        request = SampleTrajectories._request_class(scene=scene, count=count, seed=seed, time_budget=time_budget,
                                                    num_waypoints=num_waypoints)
        return _call(self._proxies['sample_trajectories'], request, ok).trajectories

    def correct(self, scene, trajectory, waypoint_index, joint_positions=None, tool_pose=None, stop_at_contact=True):
        """The trajectory with one waypoint moved to `joint_positions` (chain order) or `tool_pose`, through the
        planner's deformation and validation; returns the CorrectWaypoint response (trajectory, method, ...)."""
        if (joint_positions is None) == (tool_pose is None):
            raise ValueError('give exactly one of joint_positions and tool_pose')
        request = CorrectWaypointRequest(scene=scene, trajectory=trajectory, waypoint_index=waypoint_index,
                                         stop_at_contact=stop_at_contact)
        if joint_positions is not None:
            request.mode = CorrectWaypointRequest.JOINT_POSITIONS
            request.joint_positions = list(joint_positions)
        else:
            request.mode = CorrectWaypointRequest.TOOL_POSE
            request.tool_pose = tool_pose
        return _call(self._proxies['correct_waypoint'], request)


class Learner(_Client):
    """learner_node's rank, feedback and get_weights."""

    RERANK = SubmitFeedback._request_class.RERANK
    ZERO_G = SubmitFeedback._request_class.ZERO_G
    INTERACTIVE = SubmitFeedback._request_class.INTERACTIVE

    def __init__(self, namespace='/coactive_learner', timeout=60.0):
        super().__init__(namespace, {'rank': RankTrajectories, 'feedback': SubmitFeedback, 'get_weights': GetWeights},
                         timeout)

    def rank(self, profile, scene, trajectories):
        """The RankTrajectories response: order (best first), scores, breakdown, weight_version."""
        request = RankTrajectories._request_class(profile=profile, scene=scene, trajectories=list(trajectories))
        return _call(self._proxies['rank'], request)

    def feedback(self, profile, scene, shown, better, kind=RERANK, request_id=''):
        """Teaches `profile` that `better` beats `shown`; returns the new weight version."""
        request = SubmitFeedback._request_class(profile=profile, scene=scene, shown=shown, better=better, type=kind,
                                                request_id=request_id)
        return _call(self._proxies['feedback'], request).version

    def weights(self, profile):
        """The profile's latest coactive_msgs/Weights."""
        request = GetWeights._request_class(profile=profile, latest=True)
        return _call(self._proxies['get_weights'], request).weights


class Markers(_Client):
    """The marker server's set_scene: show a scene that comes from no task file."""

    def __init__(self, namespace='/coactive_markers', timeout=60.0):
        super().__init__(namespace, {'set_scene': SetScene}, timeout)

    def set_scene(self, scene, seed=0, timeout=0.0):
        """Samples, ranks and shows `scene`, whose poses may be in any TF frame (header.frame_id) and whose empty
        start_positions are taken from /joint_states; returns the scene as planned (base link, start filled in)."""
        request = SetScene._request_class(scene=scene, seed=seed, timeout=timeout)
        return _call(self._proxies['set_scene'], request).resolved
