# Acknowledgement of a lockstep consumer (sim/lockstep_ack), go2_sim_bullet/README.md
# "Lockstep protocol": "I have finished everything stamped up to header.stamp; before this
# message I published, on each of my output topics that other lockstep consumers read, the
# message stamped outputs[i].stamp" (the newest one on that topic, which may be older).
std_msgs/Header header          # stamp: the sim time acknowledged; frame_id: consumer name
go2_msgs/TopicStamp[] outputs
