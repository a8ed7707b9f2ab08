#include <gtest/gtest.h>

#include <fstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/particle_text.h"
#include "fedem_terramechanics/io/vtk_writer.h"

using namespace fedem_terramechanics;

TEST(ParticleText, RoundTripsExactly) {
  std::vector<io::SphereRecord> s = {{{0.1, 0.2, 1.0 / 3.0}, 0.005}, {{-1e-3, 2.5, 0.0}, 0.0070000001}};
  const std::string p = ::testing::TempDir() + "bed.xyzr";
  io::writeParticleText(p, s);
  const auto r = io::readParticleText(p);
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].position_m, s[0].position_m);
  EXPECT_EQ(r[1].radius_m, s[1].radius_m);
}

TEST(ParticleText, BadLinesAreNamedByFileAndLine) {
  const std::string p = ::testing::TempDir() + "bad.xyzr";
  auto expect = [&](const std::string& text, const std::string& needle) {
    std::ofstream(p) << text;
    try {
      io::readParticleText(p);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const core::Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect("# comment\n0 0 0 0.005\n0 0 0.005\n", ":3: expected 'x y z radius'");
  expect("0 0 0 -0.005\n", ":1: radius must be positive");
  expect("0 0 nan 0.005\n", ":1:");
  expect("0 0 0 0.005 7\n", ":1: more than 4 values");
  expect("# nothing\n", "holds no spheres");
  EXPECT_THROW(io::readParticleText("/no/such.xyzr"), core::Error);
}

TEST(ParticleText, ADeviceIsRefusedNotRead) { EXPECT_THROW(io::readParticleText("/dev/zero"), core::Error); }

TEST(Vtk, WritesParticlesAndSurfaces) {
  core::Particles p;
  p.add({0, 0, 0}, 0.005, 2400);
  p.add({0.01, 0, 0}, 0.006, 2400);
  const std::string a = ::testing::TempDir() + "p.vtk", b = ::testing::TempDir() + "s.vtk";
  io::writeParticlesVtk(a, p, {0.0, -0.002}, "dz");
  std::ifstream in(a);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("POINTS 2 double"), std::string::npos);
  EXPECT_NE(text.find("SCALARS dz double 1"), std::string::npos);
  EXPECT_THROW(io::writeParticlesVtk(a, p, {1.0}), core::Error);
  core::MeshSurface s("plate", core::makeRectangleMesh(0, 1, 0, 1, 0, 2, 2), 0);
  io::writeSurfaceVtk(b, s);
  std::ifstream in2(b);
  std::string t2((std::istreambuf_iterator<char>(in2)), {});
  EXPECT_NE(t2.find("POLYGONS 8 32"), std::string::npos);
}

#include <sys/stat.h>

#include "fedem_terramechanics/io/vtk_series.h"

TEST(Vtk, SeriesWritesAtTheChosenInterval) {
  core::DemConfig c;
  c.particle_material = core::Material{1e8, 0.3, 2400};
  c.time_step_s = 1e-5;
  core::DemSystem dem(c);
  dem.particles().add({0, 0, 0.1}, 0.005, 2400);
  dem.addSurface(
      std::make_shared<core::MeshSurface>("floor", core::makeRectangleMesh(-1, 1, -1, 1, 0, 1, 1), 0),
      c.particle_material, core::ContactPairParams{});
  const std::string dir = ::testing::TempDir() + "vtk_series";
  io::VtkSeries series(dir, 10);
  for (int s = 0; s < 35; ++s) {
    dem.step();
    series.maybeWrite(dem);
  }
  EXPECT_EQ(series.frames(), 3);  // steps 10, 20, 30
  struct stat st;
  EXPECT_EQ(stat((dir + "/particles_000002.vtk").c_str(), &st), 0);
  EXPECT_EQ(stat((dir + "/surface0_000002.vtk").c_str(), &st), 0);
  EXPECT_EQ(stat((dir + "/series.pvd").c_str(), &st), 0);
}
