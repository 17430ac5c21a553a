# A victim track: confirmed only after repeated, spatially deduplicated evidence.
uint8 TENTATIVE=0
uint8 CONFIRMED=1
uint8 REJECTED=2

uint32 id
uint8 state                     # TENTATIVE, CONFIRMED or REJECTED
geometry_msgs/Point position    # fused position in map [m]
float32 confidence              # track support in [0, 1]
uint32 observation_count        # number of deduplicated observations
time first_seen                 # stamp of the first observation
time confirmed_stamp            # stamp of confirmation (zero while not confirmed)
string label                    # posture/appearance class or scenario name (ground truth)
