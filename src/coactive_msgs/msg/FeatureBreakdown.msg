# One trajectory's score split by feature group: score = object_object + robot + object + object_env.
float64 object_object   # w_O . phi_O (object-object interactions, 196 features)
float64 robot           # the phi_robot part of w_E . phi_E (arm configuration, 27 features)
float64 object          # the phi_obj part of w_E . phi_E (held-object orientation and motion, 28 features)
float64 object_env      # the phi_obj_env part of w_E . phi_E (held object against the environment, 20 features)
