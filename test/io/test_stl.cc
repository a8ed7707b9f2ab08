#include <gtest/gtest.h>

#include <fstream>

#include "fedem_terramechanics/core/error.h"
#include "fedem_terramechanics/io/stl_reader.h"

using namespace fedem_terramechanics;

TEST(Stl, BinaryRoundTripMergesVertices) {
  const core::TriangleMesh m = core::makeCylinderMesh(0.16, 0.15, 24, 2);
  const std::string p = ::testing::TempDir() + "c.stl";
  io::writeBinaryStl(m, p);
  const core::TriangleMesh r = io::readStl(p);
  EXPECT_EQ(r.size(), m.size());
  EXPECT_EQ(r.vertices.size(), m.vertices.size());
  EXPECT_NEAR(r.boundsMax().x(), 0.16, 1e-6);
}

TEST(Stl, Ascii) {
  const std::string p = ::testing::TempDir() + "a.stl";
  std::ofstream(p)
      << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
         "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
         "endloop\nendfacet\nendsolid t\n";
  const core::TriangleMesh r = io::readStl(p);
  EXPECT_EQ(r.size(), 2u);
  EXPECT_EQ(r.vertices.size(), 4u);
}

TEST(Stl, TruncatedAndMalformedFilesAreNamed) {
  const core::TriangleMesh m = core::makeCylinderMesh(0.16, 0.15, 8, 1);
  const std::string p = ::testing::TempDir() + "t.stl";
  io::writeBinaryStl(m, p);
  std::ifstream in(p, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), {});
  std::ofstream(p, std::ios::binary) << data.substr(0, data.size() - 20);
  try {
    io::readStl(p);
    FAIL();
  } catch (const core::Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos);
  }
  std::ofstream(p) << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nendsolid\n";
  EXPECT_THROW(io::readStl(p), core::Error);
  EXPECT_THROW(io::readStl("/no/such.stl"), core::Error);
}

TEST(Stl, ADeviceOrAFolderIsRefusedNotRead) {
  // /dev/zero would be read without end.
  for (const char* path : {"/dev/zero", "/tmp"}) {
    try {
      io::readStl(path);
      ADD_FAILURE() << "read " << path;
    } catch (const core::Error& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("STL file '") + path + "' is not a regular file"),
                std::string::npos)
          << e.what();
    }
  }
}
