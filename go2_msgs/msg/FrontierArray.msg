# All frontier candidates of one planning cycle.
std_msgs/Header header
string method                   # scorer plugin name (e.g. go2_frontier/SituationAwareScorer)
int32 selected_id               # id of the chosen frontier, -1 when none
bool exploration_finished       # true when no reachable frontier is left
go2_msgs/Frontier[] frontiers
