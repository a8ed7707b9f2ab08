# The terrain's answer to one BodyStates exchange (terrain_node, docs/cosim.md). Forces are those of
# the terrain on each body, world axes, torques about the link origin (the wheel centre).
Header header                  # stamp: the start of the exchange answered (its BodyStates stamp)
string error                   # empty; else why the exchange was refused (nothing was stepped: send it
                               # again, mended) or why the terrain stopped (the node then exits)
string[] names                 # the bodies' URDF links, in the order of cosim.body_links
geometry_msgs/Wrench[] wrenches  # each body's mean over the exchange period [N, N m]
float64[] gross_traction       # G: mean sum of the contact forces' positive parts along the heading [N]
float64[] resistance           # R: the same of the negative parts (<= 0) [N]
float64[] sinkage              # at the exchange's start: undisturbed surface - lowest rim point [m]
uint32[] contact_count         # at the exchange's end
