# One version of a profile's learned score function s(x, y) = w_O . phi_O + w_E . phi_E.
string profile            # a user on a robot, e.g. "alice@baxter"
uint64 version            # 0 is the all-zero start; each accepted feedback or set/reset/rollback adds one
float64[] object_object   # w_O, 196 values (4 x 7 x 7 blocks, SPEC section 4)
float64[] environment     # w_E, 75 values: phi_robot (27), phi_obj (28), phi_obj_env (20)
