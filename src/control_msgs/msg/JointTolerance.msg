# A tolerance on one joint of a FollowJointTrajectory goal (control_msgs 1.5): 0 means the controller's default,
# a negative value no tolerance at all.
string name
float64 position
float64 velocity
float64 acceleration
