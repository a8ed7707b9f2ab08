"""What the example controllers read about the rig from the parameter server."""
import time
import xml.etree.ElementTree as ET

import rospy


def wheel_radius_from_urdf(wait_s=10.0):
    """The wheel's radius: fedem_sim/loaded/wheel_radius_m, which the simulator sets once it has loaded the
    wheel (for a mesh wheel, its largest distance from the axle), waited for up to wait_s; else the
    radius of the wheel link's collision cylinder in robot_description (the link named by
    fedem_sim/node/wheel_link); 0.0 when there is neither."""
    end = time.time() + wait_s  # wall time: /clock may not run yet
    while time.time() < end:
        if rospy.has_param("fedem_sim/loaded/wheel_radius_m"):
            return float(rospy.get_param("fedem_sim/loaded/wheel_radius_m"))
        time.sleep(0.1)
    link = rospy.get_param("fedem_sim/node/wheel_link", "wheel")
    for l in ET.fromstring(rospy.get_param("robot_description")).iter("link"):
        if l.get("name") == link:
            cyl = l.find("collision/geometry/cylinder")
            if cyl is not None:
                return float(cyl.get("radius"))
    return 0.0
