#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fedem_terramechanics/core/contact/hertz_mindlin.h"
#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/core/rig/wheel_simulation.h"
#include "fedem_terramechanics/core/terrain/terrain_factory.h"
#include "fedem_terramechanics/io/stl_reader.h"
#include "fedem_terramechanics/io/urdf_wheel.h"

using namespace fedem_terramechanics;

namespace {
const std::string kSrc = FEDEM_SOURCE_DIR;
std::string read(const std::string& rel) {
  std::ifstream in(kSrc + "/" + rel);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
io::PackageResolver resolver() {
  return [](const std::string& pkg) { return pkg == "fedem_terramechanics" ? kSrc : std::string(); };
}
std::string errorOf(const std::string& fixture, const io::UrdfWheelOptions& opt = {}) {
  try {
    io::wheelFromUrdf(read("test/fixtures/urdf/" + fixture), opt, resolver());
  } catch (const core::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(UrdfWheel, Minimal) {
  const io::UrdfWheel w = io::wheelFromUrdf(read("test/fixtures/urdf/wheel_minimal.urdf"), {}, resolver());
  EXPECT_DOUBLE_EQ(w.geometry.radius_m, 0.1);
  EXPECT_DOUBLE_EQ(w.geometry.width_m, 0.05);
  EXPECT_DOUBLE_EQ(w.geometry.mass_kg, 2.0);
  EXPECT_DOUBLE_EQ(w.geometry.inertia_diagonal_kg_m2.y(), 0.02);
  EXPECT_FALSE(w.geometry.from_mesh);
  EXPECT_EQ(w.geometry.joint_axis_sign, 1.0);
  EXPECT_EQ(w.parent_link, "base");
}

TEST(UrdfWheel, Full) {
  io::UrdfWheelOptions opt;
  opt.wheel_link = "drive_wheel";
  opt.wheel_joint = "drive_joint";
  const io::UrdfWheel w = io::wheelFromUrdf(read("test/fixtures/urdf/wheel_full.urdf"), opt, resolver());
  EXPECT_DOUBLE_EQ(w.geometry.radius_m, 0.2);
  EXPECT_DOUBLE_EQ(w.geometry.width_m, 0.1);
  EXPECT_DOUBLE_EQ(w.geometry.mass_kg, 12.5);
  EXPECT_NEAR(w.geometry.inertia_diagonal_kg_m2.y(), 0.2, 1e-12);  // izz of the rotated inertial frame
  EXPECT_EQ(w.geometry.joint_axis_sign, -1.0);
  EXPECT_EQ(w.parent_link, "carriage");
  EXPECT_TRUE(w.joint_origin.translation().isApprox(Eigen::Vector3d(0.1, 0, -0.3)));
}

TEST(UrdfWheel, ShippedRigLoads) {
  const io::UrdfWheel w = io::wheelFromUrdf(read("urdf/single_wheel_rig.urdf"), {}, resolver());
  EXPECT_DOUBLE_EQ(w.geometry.radius_m, 0.16);
  EXPECT_DOUBLE_EQ(w.geometry.width_m, 0.15);
  EXPECT_NEAR(w.geometry.inertia_diagonal_kg_m2.y(), 0.128, 1e-12);
}

TEST(UrdfWheel, ShippedGrouseredRigLoadsItsMesh) {
  const io::UrdfWheel w = io::wheelFromUrdf(read("urdf/grousered_wheel_rig.urdf"), {}, resolver());
  EXPECT_TRUE(w.geometry.from_mesh);
  EXPECT_NEAR(w.geometry.radius_m, 0.16, 1e-6);  // the grouser tips (the STL holds floats)
  EXPECT_NEAR(w.geometry.width_m, 0.15, 1e-6);
  EXPECT_EQ(w.geometry.mesh.triangles.size(), 1848u);  // 132 profile edges x (6 strips x 2 + 2 caps)
  // Between the grousers the rim is at 0.15 m; twelve tips at 0.16 m, two corners each, at 7 places across.
  int tips = 0;
  double rim = 1.0;
  for (const auto& v : w.geometry.mesh.vertices) {
    const double r = std::hypot(v.x(), v.z());
    if (r < 1e-9) continue;  // the caps' centres on the axle
    rim = std::min(rim, r);
    tips += r > 0.16 - 1e-6;
  }
  EXPECT_NEAR(rim, 0.15, 1e-6);
  EXPECT_EQ(tips, 12 * 2 * 7);
}

TEST(UrdfWheel, TheGrouseredWheelsProbeRadiusComesFromItsMesh) {
  const io::UrdfWheel w = io::wheelFromUrdf(read("urdf/grousered_wheel_rig.urdf"), {}, resolver());
  // Tilted a little off one grouser, it stands on that grouser's lower row of corners: 7 across.
  EXPECT_EQ(core::fewestRimVerticesOnGround(w.geometry, 1e-5), 7);
  core::SceneConfig scene;
  scene.wheel.mesh_probe_radius_m = 0.0;  // from the mesh
  const double r = core::resolvedProbeRadius(scene, w.geometry);
  const core::ContactLaw law =
      core::ContactLaw::make(scene.wheel.material, scene.terrain.rigid.material, scene.wheel.terrain_contact);
  EXPECT_DOUBLE_EQ(r, core::meshProbeRadius(w.geometry, scene.rig.vertical_load_n, law.e_star_pa, 0.1));
  // The seed's 2 MPa wheel under 1295 N on 7 corners: about 45 mm (the 20 mm default tripped the rig's
  // 25 % probe guard as the grousers landed; 50 mm set by hand ran through).
  EXPECT_GT(r, 0.03);
  EXPECT_LT(r, 0.06);
  // The simulation works it out once and says what its terrain uses.
  EXPECT_DOUBLE_EQ(core::WheelSimulation(scene, w.geometry).meshProbeRadius(), r);
  scene.wheel.mesh_probe_radius_m = 0.02;  // set by hand: used as it is
  EXPECT_EQ(core::resolvedProbeRadius(scene, w.geometry), 0.02);
}

TEST(UrdfWheel, TextThatIsNotUtf8IsRefusedBeforeItIsParsed) {
  // A character cut short at the end (the XML parser would step past the text's end) and a stray
  // continuation byte; well-formed multi-byte characters (a comment in Greek) pass.
  const std::string good = read("test/fixtures/urdf/wheel_minimal.urdf");
  for (const auto& [text, where] : {std::pair<std::string, std::string>{good + "<!-- \xea\xea", "byte "},
                                    {"<robot name=\"a\">\n\x80</robot>", "byte 17, line 2"}}) {
    try {
      io::wheelFromUrdf(text, {}, resolver());
      ADD_FAILURE() << "parsed";
    } catch (const core::Error& e) {
      EXPECT_NE(std::string(e.what()).find("malformed URDF: not UTF-8 text (" + where), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(io::wheelFromUrdf(good + "<!-- \xce\xb1\xce\xb2 -->\n", {}, resolver()));
}

TEST(UrdfWheel, EveryInvalidFixtureNamesLinkAndProblem) {
  EXPECT_NE(errorOf("wheel_invalid_malformed.urdf").find("malformed URDF"), std::string::npos);
  EXPECT_NE(errorOf("wheel_invalid_no_link.urdf").find("link 'wheel': no such link"), std::string::npos);
  EXPECT_NE(errorOf("wheel_invalid_no_link.urdf").find("tyre"), std::string::npos);  // lists what there is
  EXPECT_NE(errorOf("wheel_invalid_fixed_joint.urdf").find("must be continuous or revolute"),
            std::string::npos);
  EXPECT_NE(
      errorOf("wheel_invalid_zero_radius.urdf").find("link 'wheel': collision cylinder needs a positive"),
      std::string::npos);
  EXPECT_NE(errorOf("wheel_invalid_missing_mesh.urdf").find("collision mesh cannot be read"),
            std::string::npos);
  EXPECT_NE(errorOf("wheel_invalid_missing_mesh.urdf").find("no_such_wheel.stl"), std::string::npos);
  EXPECT_NE(errorOf("wheel_invalid_no_inertial.urdf").find("no <inertial>"), std::string::npos);
  EXPECT_NE(errorOf("wheel_invalid_axis.urdf").find("axle along y"), std::string::npos);
  EXPECT_NE(errorOf("wheel_invalid_box.urdf").find("cylinder or a mesh"), std::string::npos);
  io::UrdfWheelOptions opt;
  opt.wheel_joint = "no_joint";
  EXPECT_NE(errorOf("wheel_minimal.urdf", opt).find("no joint named 'no_joint'"), std::string::npos);
}

TEST(UrdfWheel, MeshWheelWithScaleAndFileUri) {
  const std::string stl = ::testing::TempDir() + "wheel_mm.stl";
  io::writeBinaryStl(core::makeCylinderMesh(160.0, 150.0, 64, 2), stl);  // millimetres
  std::string xml = read("test/fixtures/urdf/wheel_minimal.urdf");
  const std::string cyl = "<geometry><cylinder radius=\"0.1\" length=\"0.05\"/></geometry>";
  const auto at = xml.find(cyl);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, cyl.size(),
              "<geometry><mesh filename=\"file://" + stl + "\" scale=\"0.001 0.001 0.001\"/></geometry>");
  // The fixture's collision origin turns z into y; the STL's axle is already y, so drop the rotation.
  xml.replace(xml.find("<origin rpy=\"1.5707963267948966 0 0\"/>\n      <geometry><mesh"), 38, "");
  const io::UrdfWheel w = io::wheelFromUrdf(xml, {}, resolver());
  EXPECT_TRUE(w.geometry.from_mesh);
  EXPECT_NEAR(w.geometry.radius_m, 0.16, 1e-6);
  EXPECT_NEAR(w.geometry.width_m, 0.15, 1e-6);
  EXPECT_EQ(w.geometry.mesh.size(), 64u * 2 * 2 + 2 * 64);
}

TEST(UrdfWheel, PackageUriNeedsAKnownPackage) {
  EXPECT_EQ(io::resolveMeshPath("package://fedem_terramechanics/urdf/x.stl", resolver()),
            kSrc + "/urdf/x.stl");
  EXPECT_THROW(io::resolveMeshPath("package://unknown_pkg/x.stl", resolver()), core::Error);
  EXPECT_THROW(io::resolveMeshPath("http://example/x.stl", resolver()), core::Error);
}

TEST(UrdfWheel, AWheelLinkTurnedOnItsJointHasItsWheelFrameTurnedBack) {
  // A rover's wheel: the link's z is the axle, the joint origin turns it onto the parent's -y; the
  // joint is found from the link.
  const std::string xml = R"(<robot name="r">
    <link name="base"><inertial><mass value="20"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
    <link name="wheel_fl"><inertial><mass value="2"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.2"/></inertial>
      <collision><geometry><cylinder radius="0.12" length="0.08"/></geometry></collision></link>
    <joint name="fl_joint" type="continuous"><parent link="base"/><child link="wheel_fl"/>
      <origin xyz="0.2 0.25 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/></joint></robot>)";
  io::UrdfWheelOptions opt;
  opt.wheel_link = "wheel_fl";
  opt.wheel_joint = "";
  const io::UrdfWheel w = io::wheelFromUrdf(xml, opt, resolver());
  EXPECT_EQ(w.joint_name, "fl_joint");
  EXPECT_DOUBLE_EQ(w.geometry.radius_m, 0.12);
  EXPECT_EQ(w.geometry.joint_axis_sign, -1.0);
  const Eigen::Matrix3d joint_rot = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (double angle : {0.0, 0.7, -2.0}) {
    // The link turned by the joint angle about its axis: the wheel frame spins about its own -y.
    const Eigen::Matrix3d link =
        joint_rot * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d wheel = link * w.wheelFrameInLink();
    EXPECT_TRUE(wheel.isApprox(Eigen::AngleAxisd(-angle, Eigen::Vector3d::UnitY()).toRotationMatrix(), 1e-12))
        << angle << "\n"
        << wheel;
  }
  opt.wheel_link = "base";
  try {
    io::wheelFromUrdf(xml, opt, resolver());
    ADD_FAILURE() << "the root link taken as a wheel";
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("'base': is the root link: no joint drives it"), std::string::npos)
        << e.what();
  }
}
