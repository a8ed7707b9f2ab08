# Command for the single-wheel rig. In lock-step mode (node.lock_step) each message received
# advances the simulation by node.control_period_s of simulated time.
Header header
float64 angular_velocity   # wheel spin about the axle (+y, REP 103) [rad/s]
float64 linear_velocity    # carriage speed along +x [m/s]; ignored in free rig mode
