# An object in the robot's environment, as the planner and the learner see it.
# Attribute values (M = 7, this fixed order is the order of the learner's feature blocks):
uint8 HEAVY = 0
uint8 FRAGILE = 1
uint8 SHARP = 2
uint8 HOT = 3
uint8 LIQUID = 4
uint8 ELECTRONIC = 5
uint8 HUMAN = 6

string id                        # unique within the scene, e.g. "laptop_1"
string type                      # what it is, e.g. "laptop", "egg_carton"; informational
shape_msgs/SolidPrimitive shape  # BOX (x, y, z sizes), CYLINDER (height, radius), SPHERE (radius); metres
geometry_msgs/Pose pose          # pose of the shape's centre in Scene.header.frame_id
uint8[] attributes               # attribute values from the list above, each at most once
bool is_table                    # a supporting surface (tables, counters, conveyor belts)
bool is_human                    # a person; implies the HUMAN attribute
