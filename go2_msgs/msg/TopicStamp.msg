# The stamp of the newest message on one topic (lockstep bookkeeping).
string topic                    # relative topic name as advertised (e.g. projected_map)
time stamp
