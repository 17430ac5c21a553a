# Victim tracks (victims/tracks) or ground truth victims (sim/ground_truth/victims).
std_msgs/Header header
go2_msgs/Victim[] victims
