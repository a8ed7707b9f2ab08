<?xml version="1.0"?>
<package format="2">
  <name>fedem_downstream_check</name>
  <version>0.1.0</version>
  <description>
    A package that uses fedem_terramechanics as a user's package does, built beside it in one
    workspace by the tests: its messages, its core library, and executables named like its own.
  </description>
  <maintainer email="dev@fedem-terramechanics.invalid">fedem_terramechanics developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>fedem_terramechanics</depend>
  <depend>roscpp</depend>
  <test_depend>gtest</test_depend>
</package>
