# Installs the Python helpers (src/fedem_terramechanics) with catkin_python_setup(); not for pip.
from catkin_pkg.python_setup import generate_distutils_setup
from setuptools import setup

setup(**generate_distutils_setup(packages=["fedem_terramechanics"], package_dir={"": "src"}))
