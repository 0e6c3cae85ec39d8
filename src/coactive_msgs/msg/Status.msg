# Outcome of a coactive service call. Every response carries one; callbacks always return true and
# report failure here, so a client sees why a call failed instead of "service call failed".
# Codes are grouped: 0 success, 1-19 request validation, 20-39 planning, 40-59 learning, 60+ internal.
uint8 OK = 0
uint8 INVALID_ARGUMENT = 1      # a field is malformed (empty where required, wrong enum value, ...)
uint8 NON_FINITE = 2            # a number is NaN or infinite
uint8 WRONG_JOINT_COUNT = 3     # joint vector length differs from the arm's degrees of freedom
uint8 UNKNOWN_JOINT = 4         # a joint name is not in the planning chain
uint8 UNKNOWN_FRAME = 5         # a frame_id the planner does not know
uint8 UNKNOWN_LINK = 6          # a base/tip link absent from the robot description
uint8 COUNT_OUT_OF_RANGE = 7    # a count is zero or above the node's cap
uint8 DUPLICATE_ID = 8          # two scene objects (or trajectories) share an id
uint8 INVALID_SHAPE = 9         # unknown primitive type, wrong number of dimensions, or a non-positive size
uint8 REQUEST_TOO_LARGE = 10    # the request exceeds a size cap (objects, waypoints, trajectories)
uint8 WAYPOINT_COUNT_MISMATCH = 11  # per-waypoint arrays disagree in length, or trajectories differ in length
uint8 INDEX_OUT_OF_RANGE = 12   # a waypoint index beyond the trajectory
uint8 INVALID_TRAJECTORY = 13   # a given trajectory is not valid in the given scene (limits, collisions)
uint8 START_IN_COLLISION = 20   # the start configuration collides
uint8 START_OUT_OF_LIMITS = 21  # the start configuration violates joint limits
uint8 GOAL_UNREACHABLE = 22     # no collision-free IK solution for the goal pose
uint8 PLANNING_FAILED = 23      # the planner found fewer trajectories than asked within the time budget
uint8 IN_COLLISION = 24         # a checked path collides (CompleteTrajectory, CorrectWaypoint)
uint8 LIMITS_VIOLATED = 25      # a checked path leaves the joint position or velocity limits
uint8 TARGET_UNREACHABLE = 26   # a corrected waypoint's tool pose has no IK solution
uint8 DEADLINE_EXCEEDED = 27    # the call's wall-clock deadline passed before it found an answer
uint8 UNKNOWN_PROFILE = 40      # no weights stored for this profile
uint8 UNKNOWN_VERSION = 41      # no such weight version for this profile
uint8 DIMENSION_MISMATCH = 42   # a weight vector of the wrong length
uint8 SCENE_MISMATCH = 43       # a trajectory was made for another scene than the one given
uint8 SAME_TRAJECTORY = 44      # feedback whose better trajectory equals the shown one
uint8 INVALID_FEEDBACK_TYPE = 45  # feedback type outside RERANK / ZERO_G / INTERACTIVE
uint8 STORE_ERROR = 60          # the durable store could not write; nothing was changed
uint8 INTERNAL_ERROR = 61       # an unexpected exception; the node stays up

uint8 code        # one of the constants above
string message    # human-readable reason; names the field, index or id at fault
