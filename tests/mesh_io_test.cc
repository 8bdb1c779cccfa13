// Reading and writing meshes: round trips in every format, parse errors,
// atomic writes.
#include "cdsp/io/mesh_io.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <csignal>
#include <cstring>
#include <random>

#include "cdsp/core/procedural_shapes.h"
#include "cdsp/io/io_errors.h"
#include "tests/test_support.h"

namespace cdsp {
namespace {

using testing::FileBytes;
using testing::FileExists;
using testing::ScratchFolder;

// A torus with coordinates that no short decimal represents, and two
// unreferenced vertices (first and last) that must survive every format
// that stores vertices.
Mesh AwkwardMesh() {
  const Mesh torus = Torus(3, 1, 16, 9).mesh;
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  Mesh mesh;
  mesh.positions = {1.0 / 3.0, -2.0 / 7.0, 1e-300};
  for (double x : torus.positions) mesh.positions.push_back(x + noise(random));
  mesh.positions.insert(mesh.positions.end(), {0.1, 0.2, -5e17});
  for (const auto& f : torus.faces)
    mesh.faces.push_back({f[0] + 1, f[1] + 1, f[2] + 1});
  return mesh;
}

void ExpectSameMesh(const Mesh& expected, const Mesh& actual) {
  ASSERT_EQ(expected.num_vertices(), actual.num_vertices());
  ASSERT_EQ(expected.num_faces(), actual.num_faces());
  // Bit-exact: operator== on doubles.
  EXPECT_TRUE(expected.positions == actual.positions);
  EXPECT_TRUE(expected.faces == actual.faces);
}

class RoundTrip
    : public ::testing::TestWithParam<std::pair<const char*, bool>> {};

TEST_P(RoundTrip, KeepsEveryVertexBitExact) {
  const auto [extension, binary] = GetParam();
  ScratchFolder folder;
  const Mesh mesh = AwkwardMesh();
  const std::string path = folder.File(std::string("mesh") + extension);
  WriteOptions options;
  options.binary = binary;
  WriteMesh(path, mesh, options);
  ExpectSameMesh(mesh, ReadMesh(path));
}

INSTANTIATE_TEST_SUITE_P(Formats, RoundTrip,
                         ::testing::Values(std::make_pair(".obj", false),
                                           std::make_pair(".off", false),
                                           std::make_pair(".ply", false),
                                           std::make_pair(".ply", true),
                                           std::make_pair(".PLY", true)));

TEST(MeshIo, BinaryPlyStoresTheDoublesThemselves) {
  ScratchFolder folder;
  const Mesh mesh = AwkwardMesh();
  WriteOptions options;
  options.binary = true;
  WriteMesh(folder.File("m.ply"), mesh, options);
  const std::string bytes = FileBytes(folder.File("m.ply"));
  const std::size_t body = bytes.find("end_header\n") + 11;
  double first[3];
  std::memcpy(first, bytes.data() + body, sizeof first);
  EXPECT_EQ(first[0], 1.0 / 3.0);
  EXPECT_EQ(first[1], -2.0 / 7.0);
  EXPECT_EQ(first[2], 1e-300);
  // 3 doubles per vertex, then 1 + 3 × 4 bytes per face.
  EXPECT_EQ(bytes.size(),
            body + 24 * mesh.num_vertices() + 13 * mesh.num_faces());
}

TEST(MeshIo, StlRoundTripKeepsEveryCorner) {
  const Mesh mesh = AwkwardMesh();
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    ScratchFolder folder;
    WriteOptions options;
    options.binary = binary;
    WriteMesh(folder.File("m.stl"), mesh, options);
    const Mesh read = ReadMesh(folder.File("m.stl"));
    // STL has no shared vertices: the two unreferenced ones are gone and
    // corners are welded back by position.
    EXPECT_EQ(read.num_vertices(), mesh.num_vertices() - 2);
    ASSERT_EQ(read.num_faces(), mesh.num_faces());
    for (int f = 0; f < mesh.num_faces(); ++f) {
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d expected = mesh.vertex(mesh.faces[f][c]);
        const Eigen::Vector3d actual = read.vertex(read.faces[f][c]);
        if (binary) {
          // The format stores 32-bit floats.
          EXPECT_EQ(actual, expected.cast<float>().cast<double>());
        } else {
          EXPECT_EQ(actual, expected);
        }
      }
    }
  }
}

TEST(MeshIo, PlyAttributesRoundTrip) {
  const Mesh mesh = AwkwardMesh();
  VertexAttributes attributes;
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    attributes.colors.push_back(
        {std::uint8_t(v % 256), std::uint8_t(255 - v % 256), 7});
  }
  attributes.scalars.push_back({"k1", {}});
  attributes.scalars.push_back({"k2", {}});
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    attributes.scalars[0].values.push_back(std::sqrt(v + 0.5));
    attributes.scalars[1].values.push_back(-1.0 / (v + 3));
  }
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    ScratchFolder folder;
    WriteOptions options;
    options.binary = binary;
    WriteMesh(folder.File("m.ply"), mesh, options, &attributes);
    VertexAttributes read;
    ExpectSameMesh(mesh, ReadMesh(folder.File("m.ply"), {}, &read));
    EXPECT_TRUE(read.colors == attributes.colors);
    ASSERT_EQ(read.scalars.size(), 2u);
    EXPECT_EQ(read.scalars[0].name, "k1");
    EXPECT_EQ(read.scalars[1].name, "k2");
    EXPECT_TRUE(read.scalars[0].values == attributes.scalars[0].values);
    EXPECT_TRUE(read.scalars[1].values == attributes.scalars[1].values);
  }
}

TEST(MeshIo, RefusesAttributesItCannotWrite) {
  ScratchFolder folder;
  const Mesh mesh = AwkwardMesh();
  VertexAttributes colors;
  colors.colors.resize(mesh.num_vertices());
  EXPECT_THROW(WriteMesh(folder.File("m.obj"), mesh, {}, &colors),
               InvalidInputError);
  VertexAttributes short_scalar;
  short_scalar.scalars.push_back({"k1", {1, 2, 3}});
  EXPECT_THROW(WriteMesh(folder.File("m.ply"), mesh, {}, &short_scalar),
               InvalidInputError);
  VertexAttributes bad_name;
  bad_name.scalars.push_back(
      {"two words", std::vector<double>(mesh.num_vertices())});
  EXPECT_THROW(WriteMesh(folder.File("m.ply"), mesh, {}, &bad_name),
               InvalidInputError);
  WriteOptions binary;
  binary.binary = true;
  EXPECT_THROW(WriteMesh(folder.File("m.off"), mesh, binary),
               InvalidInputError);
  Mesh broken = mesh;
  broken.faces[3][1] = mesh.num_vertices();
  EXPECT_THROW(WriteMesh(folder.File("m.ply"), broken), InvalidInputError);
  EXPECT_TRUE(folder.Entries().empty());
}

// ---------------------------------------------------------------------------
// Reading the formats' variants.

TEST(MeshIo, ObjVariants) {
  ScratchFolder folder;
  const std::string path = folder.Write(
      "m.obj",
      "# comment\r\nv 0 0 0\r\nv 1 0 0 0.5 0.5 0.5\r\nvt 0 0\r\nvn 0 0 1\r\n"
      "v 0 1 0\r\nv 1 1 0\r\ng group\r\nusemtl none\r\n"
      "f 1/1/1 2/1/1 3/1/1\r\nf -3//1 -1//1 -2//1\r\n");
  const Mesh mesh = ReadMesh(path);
  ASSERT_EQ(mesh.num_vertices(), 4);
  ASSERT_EQ(mesh.num_faces(), 2);
  EXPECT_EQ(mesh.faces[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(mesh.faces[1], (std::array<int, 3>{1, 3, 2}));
  EXPECT_EQ(mesh.positions[3], 1.0);
}

TEST(MeshIo, OffVariants) {
  ScratchFolder folder;
  // Counts on the header line, comments, blank lines, colors after the
  // position and after the face.
  const std::string path = folder.Write(
      "m.off",
      "COFF 4 2 0\n# comment\n\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n"
      "0 1 0 255 0 0 255\n1 1 0 255 0 0 255\n3 0 1 2 1 0 0\n3 1 3 2\n");
  const Mesh mesh = ReadMesh(path);
  ASSERT_EQ(mesh.num_vertices(), 4);
  ASSERT_EQ(mesh.num_faces(), 2);
  EXPECT_EQ(mesh.faces[1], (std::array<int, 3>{1, 3, 2}));
}

std::string BigEndianPly() {
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\ncomment hand-made\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar intensity\nelement face 1\nproperty uchar flags\n"
      "property list uchar uint vertex_index\nelement edge 0\n"
      "property int vertex1\nend_header\n";
  auto put = [&](const void* value, int size) {
    const char* p = static_cast<const char*>(value);
    for (int i = size - 1; i >= 0; --i) bytes += p[i];
  };
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0.25f};
  for (int v = 0; v < 3; ++v) {
    for (int k = 0; k < 3; ++k) put(&xyz[3 * v + k], 4);
    bytes += char(10 * v);
  }
  bytes += char(9);  // flags
  bytes += char(3);
  for (std::uint32_t index : {0u, 1u, 2u}) put(&index, 4);
  return bytes;
}

TEST(MeshIo, BigEndianPlyWithExtraProperties) {
  ScratchFolder folder;
  VertexAttributes attributes;
  const Mesh mesh =
      ReadMesh(folder.Write("m.ply", BigEndianPly()), {}, &attributes);
  ASSERT_EQ(mesh.num_vertices(), 3);
  ASSERT_EQ(mesh.num_faces(), 1);
  EXPECT_EQ(mesh.faces[0], (std::array<int, 3>{0, 1, 2}));
  EXPECT_EQ(mesh.positions[8], 0.25);
  ASSERT_EQ(attributes.scalars.size(), 1u);
  EXPECT_EQ(attributes.scalars[0].name, "intensity");
  EXPECT_EQ(attributes.scalars[0].values, (std::vector<double>{0, 10, 20}));
}

TEST(MeshIo, ReadsScannerPropertiesAsScalars) {
  // A PLY laid out as range scanners write it (x y z confidence intensity,
  // as the Stanford scans are), with holes and isolated vertices.
  VertexAttributes attributes;
  const Mesh mesh =
      ReadMesh(testing::FixtureMesh("holes_and_isolated.ply"), {}, &attributes);
  EXPECT_EQ(mesh.num_vertices(), 165);
  EXPECT_EQ(mesh.num_faces(), 310);
  ASSERT_EQ(attributes.scalars.size(), 2u);
  EXPECT_EQ(attributes.scalars[0].name, "confidence");
  EXPECT_EQ(attributes.scalars[1].name, "intensity");
  ASSERT_EQ(attributes.scalars[1].values.size(), 165u);
  // Row i holds confidence 1 − 0.001 i and intensity 0.5 + 0.002 i.
  EXPECT_NEAR(attributes.scalars[0].values[164], 0.836, 1e-6);
  EXPECT_NEAR(attributes.scalars[1].values[164], 0.828, 1e-6);
  EXPECT_NEAR(mesh.positions[3 * 162], 1.5, 1e-12);
}

// ---------------------------------------------------------------------------
// Errors: each names the file, and the line where there is one.

void ExpectParseError(const std::string& name, const std::string& content,
                      int line, const std::string& fragment) {
  SCOPED_TRACE(name + ": " + fragment);
  ScratchFolder folder;
  const std::string path = folder.Write(name, content);
  try {
    ReadMesh(path);
    ADD_FAILURE() << "no error";
  } catch (const MeshParseError& e) {
    EXPECT_EQ(e.path(), line > 0 ? path + ":" + std::to_string(line) : path);
    EXPECT_EQ(e.line(), line);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
  }
}

TEST(MeshIoErrors, UnparsableContent) {
  ExpectParseError("a.obj", "v 0 0 0\nv 1 0\n", 2,
                   "expected three coordinates");
  ExpectParseError("b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n", 4,
                   "bad face index 'x'");
  ExpectParseError("c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4,
                   "start at 1");
  ExpectParseError("a.off", "PFF\n3 1 0\n", 1, "expected the header 'OFF'");
  ExpectParseError("b.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", 4,
                   "ends after 2 of 3 vertices");
  ExpectParseError("c.off", "OFF BINARY\n", 1, "binary OFF is not supported");
  ExpectParseError("d.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", 6,
                   "face 0 should list 3 vertex indices");
  ExpectParseError("e.off", "", 0, "empty");
  ExpectParseError("a.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", 3,
                   "no 'end_header'");
  ExpectParseError("b.ply",
                   "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n",
                   4, "unknown property type 'quad'");
  ExpectParseError(
      "c.ply",
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n0 0 0\n1 zero 0\n",
      9, "bad number 'zero'");
  std::string truncated = BigEndianPly();
  truncated.resize(truncated.size() - 3);
  ExpectParseError("d.ply", truncated, 0, "the file ends in element 'face' 0");
  ExpectParseError(
      "e.ply",
      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
      "property float y\nproperty float z\nelement tristrips 1\n"
      "property list int int vertex_indices\nend_header\n3 0 1 2\n",
      0, "triangle strips");
  ExpectParseError("f.ply",
                   "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                   "property float y\nend_header\n",
                   0, "no 'z' property");
  ExpectParseError(
      "g.ply",
      "ply\nformat binary_little_endian 1.0\nelement vertex 100000000\n"
      "property double x\nproperty double y\nproperty double z\nend_header\n",
      0,
      "announces 100000000 items of element 'vertex', more than the file can "
      "hold");
  ExpectParseError("a.stl", "hello", 0, "neither ASCII STL");
  ExpectParseError("b.stl",
                   "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n", 2,
                   "not closed");
}

TEST(MeshIoErrors, MissingFileUnknownExtensionAndFolders) {
  ScratchFolder folder;
  try {
    ReadMesh(folder.File("absent.obj"));
    ADD_FAILURE();
  } catch (const IoError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        folder.File("absent.obj") + ": cannot open: No such file or directory");
  }
  try {
    ReadMesh(folder.Write("mesh.xyz", "1 2 3\n"));
    ADD_FAILURE();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown extension '.xyz'"),
              std::string::npos);
  }
  EXPECT_THROW(ReadMesh(folder.Write("noextension", "")), IoError);
  ::mkdir(folder.File("folder.obj").c_str(), 0700);
  EXPECT_THROW(ReadMesh(folder.File("folder.obj")), IoError);
  EXPECT_THROW(WriteMesh(folder.File("folder.obj"), AwkwardMesh()), IoError);
  EXPECT_THROW(WriteMesh(folder.File("missing/mesh.obj"), AwkwardMesh()),
               IoError);
  EXPECT_EQ(folder.Entries(), (std::vector<std::string>{
                                  "folder.obj", "mesh.xyz", "noextension"}));
}

TEST(MeshIoErrors, ReadingLeavesTheInputUntouched) {
  ScratchFolder folder;
  WriteMesh(folder.File("m.obj"), AwkwardMesh());
  const std::string before = FileBytes(folder.File("m.obj"));
  struct stat stat_before, stat_after;
  ::stat(folder.File("m.obj").c_str(), &stat_before);
  ReadMesh(folder.File("m.obj"));
  ::stat(folder.File("m.obj").c_str(), &stat_after);
  EXPECT_EQ(FileBytes(folder.File("m.obj")), before);
  EXPECT_EQ(stat_before.st_mtim.tv_nsec, stat_after.st_mtim.tv_nsec);
  EXPECT_EQ(stat_before.st_mtim.tv_sec, stat_after.st_mtim.tv_sec);
}

// ---------------------------------------------------------------------------
// Atomic writes.

TEST(AtomicWrite, ReplacesAnExistingFileAndKeepsItsPermissions) {
  ScratchFolder folder;
  const std::string path = folder.Write("m.off", "old content");
  ::chmod(path.c_str(), 0640);
  WriteMesh(path, AwkwardMesh());
  ExpectSameMesh(AwkwardMesh(), ReadMesh(path));
  struct stat info;
  ::stat(path.c_str(), &info);
  EXPECT_EQ(info.st_mode & 0777, 0640u);
  EXPECT_EQ(folder.Entries(), std::vector<std::string>{"m.off"});
}

TEST(AtomicWrite, AFailedWriteLeavesNothingAndTouchesNothing) {
  // Make every write past 4 KiB fail (EFBIG), as a full disk would.
  ScratchFolder folder;
  const std::string existing = folder.Write("m.ply", "the previous result");
  Mesh large = Icosphere(4, 1).mesh;
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit old_limit;
  ::getrlimit(RLIMIT_FSIZE, &old_limit);
  rlimit limit = old_limit;
  limit.rlim_cur = 4096;
  ::setrlimit(RLIMIT_FSIZE, &limit);
  auto fails = [&](const std::string& path) {
    try {
      WriteMesh(path, large);
    } catch (const IoError& e) {
      EXPECT_NE(std::string(e.what()).find("File too large"), std::string::npos)
          << e.what();
      return true;
    }
    return false;
  };
  const bool replacing_failed = fails(existing);
  const bool creating_failed = fails(folder.File("new.ply"));
  ::setrlimit(RLIMIT_FSIZE, &old_limit);
  std::signal(SIGXFSZ, SIG_DFL);
  EXPECT_TRUE(replacing_failed);
  EXPECT_TRUE(creating_failed);
  EXPECT_EQ(FileBytes(existing), "the previous result");
  EXPECT_EQ(folder.Entries(), std::vector<std::string>{"m.ply"});
}

}  // namespace
}  // namespace cdsp
