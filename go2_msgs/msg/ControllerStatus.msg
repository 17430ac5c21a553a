# State of the shared local controller, for the planner and the supervisor.
uint8 IDLE=0
uint8 ACTIVE=1
uint8 REACHED=2
uint8 ABORTED=3        # the goal could not be reached: the planner blacklists it (not when its next map shows the goal in an obstacle: go2_frontier README)
uint8 PREEMPTED=4      # replaced by a newer plan: not a failure
uint8 RECOVERING=5

std_msgs/Header header
uint8 state
uint32 plan_seq                  # header.seq of the plan this status refers to
time plan_stamp                  # header.stamp of the plan this status refers to: the plan's id, unique per plan
geometry_msgs/Pose goal
float64 distance_to_goal_m
float64 path_length_m            # odometer: distance walked since mission start [m]
string message                   # reason for ABORTED, free text otherwise
