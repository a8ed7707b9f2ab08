# State of the wheel on the terrain, stamped with simulated time. Forces are those of the terrain
# on the wheel in the world frame (x forward, z up); see docs/node.md, Conventions.
Header header
string phase               # lowering | loading | driving
string terrain_model       # rigid | ...
float64 slip               # (r w - v) / max(|r w|, |v|): 1 - v/(r w) when driving [-]
float64 angular_velocity   # [rad/s]
float64 linear_velocity    # [m/s]
float64 drawbar_pull       # N = G - |R| [N]
float64 gross_traction     # G = sum of positive contact F_x [N]
float64 resistance         # R = sum of negative contact F_x (<= 0) [N]
float64 normal_force       # P = sum of contact F_z [N]
float64 driving_torque     # torque the drive applies about +y, = -(terrain torque about +y) [N m]
float64 sinkage            # undisturbed surface height under the centre - lowest rim point [m]
uint32 contact_count
geometry_msgs/Point wheel_position   # wheel centre, world [m]
uint64 step
