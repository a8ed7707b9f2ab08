# Command for the rover (rover_node). In lock-step mode (rover_node.lock_step) each message received
# advances the simulation by rover_node.control_period_s of simulated time.
Header header
float64[] wheel_speeds         # spin of each wheel about its axle, in the order of rover.wheel_links
                               # [rad/s]; empty: from `twist` through the skid-steer mixer
geometry_msgs/Twist twist      # linear.x forward speed [m/s], angular.z yaw rate [rad/s] (REP 103)
