# One exchange of the co-simulation (terrain_node, docs/cosim.md): the bodies' motion at the start of
# the exchange. The terrain advances one exchange period (cosim.exchange_period_s) with every body
# moving on with the twist given here, and answers with BodyWrenches.
Header header                  # stamp: the exchange's start in the terrain's time (0, T, 2T, ...)
string[] names                 # the bodies' URDF links, in the order of cosim.body_links
geometry_msgs/Pose[] poses     # each link's frame in the world frame (frame_id: cosim.world_frame)
geometry_msgs/Twist[] twists   # each link origin's velocity and the link's angular velocity, world axes
