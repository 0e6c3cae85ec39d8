# What the interactive-marker server (coactive_markers) shows now; latched on ~display_state and republished on
# every change and after every feedback message it handled. A simulated user reads it the way a person looks at Rviz.
std_msgs/Header header          # stamp: when this state was published; frame_id: the scene frame
string task_file                # task file of the current task; "set_scene" for a scene given on ~set_scene
uint32 task_index               # 0-based index of the current (or, after set_scene, the last) task file in the list
uint32 task_count               # number of tasks in the list
Scene scene                     # the current task
string profile                  # learner profile the feedback goes to
uint64 weight_version           # learner weight version the shown ranking was made with
uint32 num_candidates           # size of the candidate set being ranked
string[] kept_ids               # ids of the candidates that are corrections kept from earlier visits of the task
string[] proposed_ids           # ids of the candidates proposer_node made for the learned preferences
Trajectory[] top                # the shown paths (markers path_rank_1 .. path_rank_3): the top, then two lower ranks
float64[] top_scores            # s(x, y) of each shown path, same order
uint32[] shown_ranks            # 1-based rank of each shown path: 1, 2, 3, or 1 and a later page ("show other paths")
bool other_paths                # lower ranks beyond the shown ones exist ("show other paths" is in the menus)
Trajectory[] ranked             # every candidate in rank order (ranked[shown_ranks[k] - 1] is top[k])
float64[] ranked_scores         # s(x, y) of each, same order
string[] waypoint_markers       # names of the 6-DoF waypoint markers shown (on the top or the corrected path)
uint32[] waypoint_indices       # waypoint index of each of those markers, same order
bool correction_pending         # a corrected path is shown and can be submitted
Trajectory corrected            # the pending corrected trajectory; empty unless correction_pending
uint32[] corrected_waypoints    # waypoint indices moved so far in the pending correction
bool preview_shown              # a waypoint marker is being dragged and its deformation is shown (preview_path)
Trajectory preview              # that live deformation (pending targets plus the drag); empty unless preview_shown
uint32 feedback_count           # feedbacks the learner accepted for the current task
uint32 feedback_messages        # InteractiveMarkerFeedback messages handled since start (every event type)
uint32 rejected_messages        # of those, how many were ignored as malformed or inapplicable
string last_rejection           # why the last one was ignored (empty when none was)
Status last_status              # outcome of the last command (task load, re-rank, correction, submit, execution)
string robot_namespace          # namespace of the robot that executes the top trajectory; empty when none
uint32 robot_execution_id       # the robot's execution id of the last top trajectory sent; 0 when none
string executed_trajectory_id   # id of the trajectory last sent to the robot
uint32 revision                 # increments whenever the shown content changes
