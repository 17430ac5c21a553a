# Published by the simulator at every lockstep boundary k (sim/lockstep_watermark), before
# /clock and odom of t_k. For each topic that lockstep consumers read: the stamp of the
# newest message its producer had published when step k-1 was released (the consumers'
# acknowledgements up to then), and for the simulator's own topics the newest message of
# the period just simulated. A consumer answering step k uses, on each topic it reads, the
# newest message with stamp <= the announced stamp, and waits until it has received that
# one. A topic without an entry has had no message yet. The same sim time thus fixes
# every input of every consumer, whatever the transport's delivery order.
std_msgs/Header header          # stamp = t_k
uint64 step                     # k
go2_msgs/TopicStamp[] topics
