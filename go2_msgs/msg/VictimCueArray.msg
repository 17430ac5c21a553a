# All tentative victim cues currently held by the victim node (input of R(f)).
std_msgs/Header header
go2_msgs/VictimCue[] cues
