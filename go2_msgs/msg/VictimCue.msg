# One tentative victim cue from the camera detector: where it seems to be and
# how sure the detector is (s_v in the rescue-relevance term R(f)).
std_msgs/Header header          # frame of `position` (normally map), stamp of the image
uint32 id                       # id of the track the cue belongs to (0 = none yet)
geometry_msgs/Point position    # estimated victim position [m]
float32 confidence              # s_v in [0, 1]
float32 range_m                 # camera-to-cue distance when observed [m]
string source                   # detector that produced it (e.g. "colour_blob")
