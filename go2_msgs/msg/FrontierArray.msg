# All frontier candidates of one planning cycle.
std_msgs/Header header
string method                   # scorer plugin name (e.g. go2_frontier/SituationAwareScorer)
int32 selected_id               # id of the chosen frontier, -1 when none
bool exploration_finished       # true when no reachable frontier is left
go2_msgs/Frontier[] frontiers
string goal_switch_reason       # why the goal changed this cycle: first_goal, better_score, goal_gone, unreachable, blacklisted, reached; empty when it did not
time plan_stamp                 # id (header.stamp) of the plan in force after this cycle; 0 before the first plan
string mission_state            # waiting, exploring, robot_blocked, no_reachable_frontier, finished
uint32 unreachable_frontiers    # frontiers that exist but have no path (> 0: the map is not closed)
