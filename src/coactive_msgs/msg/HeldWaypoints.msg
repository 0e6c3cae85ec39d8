# Waypoints of one trajectory that an optimiser keeps exactly as they are (ProposeTrajectories: e.g. where the person
# pushed the arm, so that a refinement of their correction keeps what they showed).
uint32[] indices          # interior waypoint indices (1 .. n-2 of an n-waypoint trajectory)
