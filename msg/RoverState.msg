# The rover's wheels on the terrain, stamped with simulated time (rover_node, docs/rover.md). Forces
# are the terrain's on each wheel over the last coupling period (its mean), world axes, about the
# wheel centre.
Header header
string[] wheels                # the wheel links, in the order of rover.wheel_links
float64[] spin                 # about each wheel's axle (+y of its wheel frame) [rad/s]
float64[] slip                 # (r w - v) / max(|r w|, |v|), v along the wheel's heading [-]
float64[] sinkage              # undisturbed surface under the centre - lowest rim point [m]
float64[] gross_traction       # G: sum of the contact forces' positive parts along the heading [N]
float64[] resistance           # R: the same of the negative parts (<= 0) [N]
uint32[] contact_count
geometry_msgs/Wrench[] wrenches
# The same wrenches in each wheel's hub frame at the period's end (core::hubFrame): x its heading, y
# its axle, z = x cross y (up for a level axle); it steers and cambers with the wheel but does not
# spin: force x is the wheel's drawbar pull, y its side force, z its load; torque y the driving torque
geometry_msgs/Wrench[] hub_wrenches
