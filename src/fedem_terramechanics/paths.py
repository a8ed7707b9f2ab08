"""Where the package's files are: its data directory (what it writes) and its executables."""
import os


def data_dir():
    """$FEDEM_DATA_DIR, else $ROS_HOME/fedem_terramechanics, else ~/.ros/fedem_terramechanics: the
    same rule as the C++ side (io/data_paths.h)."""
    own = os.environ.get("FEDEM_DATA_DIR")
    if own:
        return own
    ros_home = os.environ.get("ROS_HOME") or os.path.join(os.path.expanduser("~"), ".ros")
    return os.path.join(ros_home, "fedem_terramechanics")


def executable(name):
    """The package's executable `name` from the devel or install space on CMAKE_PREFIX_PATH."""
    from catkin.find_in_workspaces import find_in_workspaces
    found = find_in_workspaces(search_dirs=["libexec"], project="fedem_terramechanics", path=name,
                               first_match_only=True)
    if not found:
        raise SystemExit("fedem_terramechanics: no executable %r on CMAKE_PREFIX_PATH (source the workspace's "
                         "setup.bash)" % name)
    return found[0]
