# The object the arm carries during the task, rigidly attached to the tool frame.
string name                      # e.g. "cup_of_water"
string type                      # what it is, e.g. "cup"; informational
shape_msgs/SolidPrimitive shape  # BOX, CYLINDER or SPHERE; dimensions as in SceneObject
uint8[] attributes               # SceneObject attribute values (HEAVY ... HUMAN), each at most once
geometry_msgs/Pose grasp         # pose of the object's centre in the tool (tip link) frame
