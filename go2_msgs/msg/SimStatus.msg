# Simulator health: locomotion state, falls, speed.
uint8 STANDING=0
uint8 WALKING=1
uint8 SITTING=2
uint8 FALLEN=3
uint8 RECOVERING=4

std_msgs/Header header
uint8 state
uint32 fall_count
uint32 collision_count
float64 sim_time_s
float64 real_time_factor         # measured sim seconds per wall second
string message
bool rigid_base                  # the simulator runs the rigid-trunk mode (no leg dynamics)
