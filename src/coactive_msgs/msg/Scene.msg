# The context x of one task: environment, held object, start configuration and goal placement.
uint8 MANIPULATION_CENTRIC = 0
uint8 ENVIRONMENT_CENTRIC = 1
uint8 HUMAN_CENTRIC = 2
uint8 PICK_PLACE = 0
uint8 POUR = 1
uint8 INSERT = 2

string id                   # unique task id, e.g. "grocery/knife_near_cashier"; trajectories carry it back
std_msgs/Header header      # frame_id: frame of every pose below; the planner and the learner take only the
                            # planning chain's base link; the marker server's ~set_scene takes any TF frame and
                            # transforms the poses into the base link (at stamp; stamp 0: the latest transform)
string robot                # robot name, e.g. "baxter" or "pr2"; informational
string arm                  # arm name, e.g. "right"; informational
string environment          # environment tag for the generalisation splits, e.g. "checkout_a"
uint8 category              # MANIPULATION_CENTRIC, ENVIRONMENT_CENTRIC or HUMAN_CENTRIC
uint8 activity              # PICK_PLACE, POUR or INSERT
SceneObject[] objects       # the environment; ids unique
HeldObject held_object      # what the arm carries
string[] joint_names        # names of the planning chain's joints, in chain order
float64[] start_positions   # start configuration, one value per joint_names entry (rad or m); ~set_scene fills an
                            # empty one from /joint_states
geometry_msgs/Pose goal_pose  # where the held object's centre should end up, in header.frame_id
