# Mission progress as the supervisor sees it (input of the evaluator).
uint8 INITIALIZING=0
uint8 RUNNING=1
uint8 COMPLETED=2       # every victim of the scenario confirmed
uint8 EXPLORED=3        # no frontier left before every victim was found
uint8 TIMED_OUT=4       # time budget used up
uint8 FAILED=5          # robot fell without recovery, a node died, ...

std_msgs/Header header
uint8 state
float64 elapsed_s
float64 budget_s
uint32 victims_confirmed
uint32 victims_total
float64 first_victim_time_s      # -1 while no victim is confirmed
float64 path_length_m
string method
string scenario
uint32 seed
string message
