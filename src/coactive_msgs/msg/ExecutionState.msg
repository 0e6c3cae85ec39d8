# Trajectory execution on the simulated robot (coactive_sim baxter_sim_node, ~state, latched): published at the joint_states
# rate while it plays or is held, on every change of `state`, and twice a second otherwise.
uint8 IDLE = 0                  # nothing to execute yet
uint8 EXECUTING = 1             # playing the trajectory back
uint8 HELD = 2                  # paused, zero-G: the wrist is held and the arm follows the applied wrench or target
uint8 VALIDATING = 3            # released: the corrected trajectory is being validated and sent as ZERO_G feedback
uint8 FINISHED = 4              # reached the last waypoint
uint8 ABORTED = 5               # replaced by a new request

std_msgs/Header header          # stamp: time of this state; frame_id: the scene frame of tool_pose
uint8 state                     # one of the constants above
uint32 execution_id             # id ExecuteTrajectory returned for this execution; 0 before the first
string trajectory_id            # id of the trajectory being played (changes after an accepted zero-G correction)
float64 progress                # 0 .. 1: playback time over the trajectory's duration
float64 time_from_start         # s, playback time within the trajectory
uint32 next_waypoint            # index of the waypoint the arm moves towards
string[] joint_names            # the planning chain's joints
float64[] positions             # their positions now (rad or m), joint_names order
geometry_msgs/Pose tool_pose    # tool (tip link) pose now, in header.frame_id
bool in_collision               # the current configuration collides (never true unless something is wrong)
uint32 corrections              # zero-G corrections the planner validated during this execution (now played)
Trajectory corrected            # the trajectory played since the last accepted correction (its id is trajectory_id);
                                # empty before the first
uint64 weight_version           # learner weight version after the last accepted ZERO_G feedback; 0 if none yet
Status last_status              # outcome of the last correction (validation + feedback), or of the request
