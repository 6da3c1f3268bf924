// SPDX-License-Identifier: MIT
// Loading meshes through Body::from_spec: every format, the transforms, and every bad input.
#include <collmap/shapes/body.hpp>

#include "mesh_loader_internal.hpp"
#include "shape_files.hpp"
#include "support/temp_folder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>

#include <sys/stat.h>

namespace collmap::shapes {
namespace {

using test::data_mesh;
using test::mesh_spec;

/// Whether text starts with prefix (with the text in the failure message).
::testing::AssertionResult starts_with(const std::string& text, const std::string& prefix) {
  if (text.rfind(prefix, 0) == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not start with '" << prefix << "'";
}

std::string invalid_message(const ShapeSpec& spec) {
  try {
    Body::from_spec(spec);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "(no InvalidInput thrown)";
}

void expect_bounds(const Body& body, const Vec3& min, const Vec3& max, double tolerance) {
  const Bounds b = body.local_bounds();
  for (Eigen::Index i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.min[i], min[i], tolerance) << "min[" << i << "]";
    EXPECT_NEAR(b.max[i], max[i], tolerance) << "max[" << i << "]";
  }
}

// Bounds of the shipped meshes, as listed in data/meshes/PROVENANCE.md (4 significant digits).
constexpr double kListed = 6e-5;

TEST(MeshLoaderTest, LoadsTurtleBot3StlInMillimetresScaledToMetres) {
  const Body b = Body::from_spec(mesh_spec(data_mesh("turtlebot3_burger_base.stl"), 0.001));
  EXPECT_EQ(b.type(), ShapeSpec::Type::Mesh);
  EXPECT_EQ(b.triangle_count(), 34320U);
  expect_bounds(b, Vec3(-0.06877, -0.06877, 0.0), Vec3(0.06877, 0.06877, 0.1415), 1e-5);
  // Welded: far fewer vertices than 3 per triangle.
  EXPECT_LT(b.mesh().vertices.size(), b.triangle_count());
}

TEST(MeshLoaderTest, LoadsJackalStlAndTurnsItIntoTheRobotFrame) {
  const Body raw = Body::from_spec(mesh_spec(data_mesh("jackal_base.stl")));
  EXPECT_EQ(raw.triangle_count(), 992U);
  expect_bounds(raw, Vec3(-0.1688, 0.0655, -0.2443), Vec3(0.1688, 0.2495, 0.25), kListed);
  // The URDF's placement: xyz 0 0 -0.0655, rpy pi/2 0 pi/2 gives 0.494 x 0.338 x 0.184 m.
  ShapeSpec s = mesh_spec(data_mesh("jackal_base.stl"));
  s.offset = Vec3(0, 0, -0.0655);
  s.rpy_deg = Vec3(90, 0, 90);
  const Bounds b = Body::from_spec(s).local_bounds();
  const Vec3 size = b.max - b.min;
  EXPECT_NEAR(size.x(), 0.494, 1e-3);
  EXPECT_NEAR(size.y(), 0.338, 1e-3);
  EXPECT_NEAR(size.z(), 0.184, 1e-3);
}

TEST(MeshLoaderTest, LoadsMir100AndRbKairosStl) {
  const Body mir = Body::from_spec(mesh_spec(data_mesh("mir100_base_collision.stl")));
  EXPECT_EQ(mir.triangle_count(), 2927U);
  expect_bounds(mir, Vec3(-0.4494, -0.2916, 0.048), Vec3(0.4489, 0.2927, 0.354), kListed);
  const Body kairos = Body::from_spec(mesh_spec(data_mesh("rbkairos_frames.stl")));
  EXPECT_EQ(kairos.triangle_count(), 18724U);
  expect_bounds(kairos, Vec3(-0.4, -0.2752, -0.093), Vec3(0.4, 0.275, 0.293), kListed);
}

TEST(MeshLoaderTest, LoadsCrazyflieColladaZUpWithItsNodeTransforms) {
  const Body cf = Body::from_spec(mesh_spec(data_mesh("crazyflie_cf2_assembly.dae")));
  EXPECT_EQ(cf.triangle_count(), 2842U);
  // Z-up kept (not 0.076 x 0.027 x 0.076) and child-node transforms applied (not 0.141 x 0.122).
  expect_bounds(cf, Vec3(-0.0382, -0.0382, -0.0161), Vec3(0.0382, 0.0382, 0.0110), kListed);
}

TEST(MeshLoaderTest, LoadsCrazyflieObj) {
  const Body cf = Body::from_spec(mesh_spec(data_mesh("cf.obj")));
  EXPECT_EQ(cf.triangle_count(), 3754U);
  expect_bounds(cf, Vec3(-0.0520, -0.0539, -0.0186), Vec3(0.0520, 0.0540, 0.0153), kListed);
}

TEST(MeshLoaderTest, LoadsAsciiPly) {
  const test_support::TempFolder dir("shapes");
  const Body cube = Body::from_spec(mesh_spec(dir.write("cube.ply", test::ply_box())));
  EXPECT_EQ(cube.triangle_count(), 12U);  // 6 quads, triangulated
  EXPECT_EQ(cube.mesh().vertices.size(), 8U);
  expect_bounds(cube, Vec3::Zero(), Vec3::Ones(), 1e-12);
}

TEST(MeshLoaderTest, LoadsGltfWithAnEmbeddedBufferAndItsNodeTranslation) {
  const test_support::TempFolder dir("shapes");
  const Body at_origin = Body::from_spec(mesh_spec(dir.write("t.gltf", test::gltf_tetrahedron())));
  EXPECT_EQ(at_origin.triangle_count(), 4U);
  expect_bounds(at_origin, Vec3::Zero(), Vec3(1, 2, 3), 1e-12);
  const Body moved =
      Body::from_spec(mesh_spec(dir.write("m.gltf", test::gltf_tetrahedron("[1, -2, 0.5]"))));
  expect_bounds(moved, Vec3(1, -2, 0.5), Vec3(2, 0, 3.5), 1e-6);
}

TEST(MeshLoaderTest, AppliesScaleThenRotationThenOffset) {
  const test_support::TempFolder dir("shapes");
  const std::string file = dir.write("box.ply", test::ply_box(1, 2, 3));
  ShapeSpec s = mesh_spec(file, 0.5);
  expect_bounds(Body::from_spec(s), Vec3::Zero(), Vec3(0.5, 1, 1.5), 1e-12);
  s.offset = Vec3(10, 0, -1);
  expect_bounds(Body::from_spec(s), Vec3(10, 0, -1), Vec3(10.5, 1, 0.5), 1e-12);

  // Yaw alone: (x, y) -> (-y, x).
  s = mesh_spec(file);
  s.rpy_deg = Vec3(0, 0, 90);
  expect_bounds(Body::from_spec(s), Vec3(-2, 0, 0), Vec3(0, 1, 3), 1e-12);
  // Roll then yaw (R = Rz * Rx): Rx(90) gives x in [0, 1], y in [-3, 0], z in [0, 2]; Rz(90)
  // then gives x in [0, 3], y in [0, 1]. The other order would give [-2, 0] x [-3, 0] x [0, 1].
  s.rpy_deg = Vec3(90, 0, 90);
  expect_bounds(Body::from_spec(s), Vec3(0, 0, 0), Vec3(3, 1, 2), 1e-12);
  // Pitch: Ry(90) maps x -> -z and z -> x.
  s.rpy_deg = Vec3(0, 90, 0);
  expect_bounds(Body::from_spec(s), Vec3(0, 0, -1), Vec3(3, 2, 0), 1e-12);
  // All together: offset + R * (scale * p).
  s = mesh_spec(file, 2.0);
  s.rpy_deg = Vec3(90, 0, 90);
  s.offset = Vec3(1, 1, 1);
  expect_bounds(Body::from_spec(s), Vec3(1, 1, 1), Vec3(7, 3, 5), 1e-12);
}

TEST(MeshLoaderTest, MeshFootprintAndRadiusComeFromTheVertices) {
  const test_support::TempFolder dir("shapes");
  ShapeSpec s = mesh_spec(dir.write("box.ply", test::ply_box(2, 1, 1)));
  s.offset = Vec3(-1, -0.5, 0);
  const Body b = Body::from_spec(s);
  const std::vector<Vec2> hull = b.footprint_hull();
  ASSERT_EQ(hull.size(), 4U);
  EXPECT_EQ(hull[0], Vec2(-1, -0.5));
  EXPECT_EQ(hull[1], Vec2(1, -0.5));
  EXPECT_EQ(hull[2], Vec2(1, 0.5));
  EXPECT_EQ(hull[3], Vec2(-1, 0.5));
  EXPECT_DOUBLE_EQ(b.radius_about_z(), std::hypot(1.0, 0.5));
  EXPECT_EQ(&b.collision_mesh(), &b.mesh());
}

// --- Bad input, with pinned messages ----------------------------------------------------------

TEST(MeshLoaderTest, RefusesMissingFile) {
  const test_support::TempFolder dir("shapes");
  const std::string file = dir.file("no_such_mesh.stl");
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file + "' does not exist");
  EXPECT_EQ(invalid_message(mesh_spec(dir.path().string())),
            "s.yaml:7: robots[1].shape.file: mesh file '" + dir.path().string() +
                "' is a folder, not a regular file");
}

TEST(MeshLoaderTest, RefusesAFifoBeforeOpeningIt) {
  // Opening a FIFO for reading waits for a writer: the type is checked first.
  const test_support::TempFolder dir("shapes");
  const std::string file = dir.file("pipe.stl");
  ASSERT_EQ(mkfifo(file.c_str(), 0600), 0);
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file +
                "' is a FIFO, not a regular file");
}

TEST(MeshLoaderTest, NamesASymbolicLinkLoop) {
  const test_support::TempFolder dir("shapes");
  const std::string file = dir.file("loop.stl");
  std::filesystem::create_symlink("loop.stl", file);
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file + "' is a symbolic link loop");
}

TEST(MeshLoaderTest, RefusesEmptyFile) {
  const test_support::TempFolder dir("shapes");
  const std::string file = dir.write("empty.stl", "");
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file + "' is empty");
}

TEST(MeshLoaderTest, RefusesCorruptedFileWithAssimpsReason) {
  const test_support::TempFolder dir("shapes");
  std::mt19937 rng(20240611);
  std::string noise(1000, '\0');
  for (char& c : noise) c = static_cast<char>(rng() & 0xffU);
  noise[0] = 'X';  // not "solid"
  const std::string file = dir.write("noise.stl", noise);
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file +
                "' cannot be read: Failed to determine STL storage representation for " + file +
                ".");
  const std::string gltf = dir.write("broken.gltf", "{\"asset\": {\"version\": \"2.0\"");
  EXPECT_TRUE(
      starts_with(invalid_message(mesh_spec(gltf)),
                  "s.yaml:7: robots[1].shape.file: mesh file '" + gltf + "' cannot be read: "));
  // assimp quotes a whole float array here: its reason is cut to 200 characters.
  std::string numbers = "x0.5";
  for (int i = 0; i < 300; ++i) numbers += " 0.25";
  const std::string dae = dir.write("bad.dae", test::collada_triangle(numbers));
  EXPECT_EQ(invalid_message(mesh_spec(dae)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + dae + "' cannot be read: " +
                ("Cannot parse string \"" + numbers).substr(0, 200) + "...");
  // The same file, readable, as a check of the writer.
  const std::string good =
      dir.write("good.dae", test::collada_triangle("0 0 0 1 0 0 0 1 0"));
  EXPECT_EQ(Body::from_spec(mesh_spec(good)).triangle_count(), 1U);
  // A binary STL cut short.
  std::string stl(84 + 50, '\0');
  stl[80] = 5;  // claims 5 triangles, holds 1
  const std::string cut = dir.write("cut.stl", stl);
  EXPECT_TRUE(
      starts_with(invalid_message(mesh_spec(cut)),
                  "s.yaml:7: robots[1].shape.file: mesh file '" + cut + "' cannot be read: "));
}

TEST(MeshLoaderTest, RefusesUnsupportedExtension) {
  const test_support::TempFolder dir("shapes");
  const std::string file = dir.write("robot.xyz", test::ply_box());
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file +
                "' has an unsupported format '.xyz'; collmap reads STL, OBJ, PLY, COLLADA (.dae) "
                "and glTF (.gltf, .glb)");
  const std::string bare = dir.write("robot", test::ply_box());
  EXPECT_EQ(invalid_message(mesh_spec(bare)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + bare +
                "' has an unsupported format (no file extension); collmap reads STL, OBJ, PLY, "
                "COLLADA (.dae) and glTF (.gltf, .glb)");
  // Upper-case extensions are fine.
  EXPECT_EQ(Body::from_spec(mesh_spec(dir.write("CUBE.PLY", test::ply_box()))).triangle_count(),
            12U);
}

TEST(MeshLoaderTest, RefusesMeshWithoutTriangles) {
  const test_support::TempFolder dir("shapes");
  const std::string points = dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_EQ(invalid_message(mesh_spec(points)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + points + "' has no triangles");
  const std::string lines = dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n");
  EXPECT_EQ(invalid_message(mesh_spec(lines)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + lines + "' has no triangles");
  const std::string no_facets = dir.write("none.stl", "solid nothing\nendsolid nothing\n");
  EXPECT_EQ(invalid_message(mesh_spec(no_facets)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + no_facets + "' has no triangles");
}

TEST(MeshLoaderTest, RefusesBadScaleOffsetAndRotation) {
  const std::string file = data_mesh("jackal_base.stl");
  EXPECT_EQ(invalid_message(mesh_spec(file, 0.0)),
            "s.yaml:7: robots[1].shape.scale: must be a number > 0, got 0");
  EXPECT_EQ(invalid_message(mesh_spec(file, -2.0)),
            "s.yaml:7: robots[1].shape.scale: must be a number > 0, got -2");
  EXPECT_EQ(invalid_message(mesh_spec(file, std::numeric_limits<double>::quiet_NaN())),
            "s.yaml:7: robots[1].shape.scale: must be a number > 0, got nan");
  EXPECT_EQ(invalid_message(mesh_spec(file, std::numeric_limits<double>::infinity())),
            "s.yaml:7: robots[1].shape.scale: must be a number > 0, got inf");
  ShapeSpec s = mesh_spec(file);
  s.offset.y() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(invalid_message(s),
            "s.yaml:7: robots[1].shape.offset[1]: must be a finite number, got inf");
  s = mesh_spec(file);
  s.rpy_deg.z() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(invalid_message(s),
            "s.yaml:7: robots[1].shape.rpy_deg[2]: must be a finite number, got nan");
}

TEST(MeshLoaderTest, RefusesConvexHullOfAFlatMesh) {
  const test_support::TempFolder dir("shapes");
  const std::string file =
      dir.write("flat.stl",
                "solid flat\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                "   vertex 0 1 0\n  endloop\n endfacet\nendsolid flat\n");
  ShapeSpec s = mesh_spec(file);
  EXPECT_EQ(Body::from_spec(s).triangle_count(), 1U);  // fine as a surface mesh
  s.convex_hull_model = true;
  EXPECT_EQ(invalid_message(s),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file +
                "' is flat: its convex hull has no volume (collision: convex_hull needs a solid)");
}

/// The message for a mesh file (robots[1].shape.file at s.yaml line 7) that cannot be read.
std::string unreadable(const std::string& file, const std::string& reason) {
  return "s.yaml:7: robots[1].shape.file: mesh file '" + file + "' cannot be read: " + reason;
}

/// A mesh fuzzer finding (tests/fuzz/regressions/mesh/<finding>) as a mesh file `name` in dir:
/// the finding without its first byte, which picked the format in the fuzzer.
std::string fuzz_finding(const test_support::TempFolder& dir, const std::string& finding,
                         const std::string& name) {
  std::ifstream in(COLLMAP_SOURCE_DIR "/tests/fuzz/regressions/mesh/" + finding, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_GT(bytes.size(), 1u) << finding;
  return dir.write(name, bytes.size() > 1 ? bytes.substr(1) : std::string());
}

TEST(MeshLoaderTest, RefusesOffFilesBeforeAssimpReadsThem) {
  // Found by the mesh fuzzer (tests/fuzz/regressions/mesh/off_face_without_indices.off.bin, whose
  // first byte selects .off): assimp's OFF importer leaves a face without indices (its
  // triangulation then aborted), and in the clang/ASan build ReadFile itself crashed on it. OFF
  // is not a documented format: it is refused by its extension, assimp never sees it.
  const test_support::TempFolder dir("mesh_invalid");
  const std::string file = fuzz_finding(dir, "off_face_without_indices.off.bin", "face.off");
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            "s.yaml:7: robots[1].shape.file: mesh file '" + file +
                "' has an unsupported format '.off'; collmap reads STL, OBJ, PLY, COLLADA (.dae) "
                "and glTF (.gltf, .glb)");
}

TEST(MeshLoaderTest, RefusesAMalformedPlyHeaderInsteadOfHanging) {
  // Found by the mesh fuzzer (tests/fuzz/regressions/mesh/ply_unknown_property_type.ply.bin,
  // first byte 2 = .ply): assimp's PLY reader did not return on this header.
  const test_support::TempFolder dir("mesh_ply_header");
  const std::string file = fuzz_finding(dir, "ply_unknown_property_type.ply.bin", "hang.ply");
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            unreadable(file, "PLY header line 5 is not a valid format, element or property line"));
  const std::string unknown_type = dir.write(
      "type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty l x\nend_header\n0\n");
  EXPECT_EQ(invalid_message(mesh_spec(unknown_type)),
            unreadable(unknown_type,
                       "PLY header line 4 is not a valid format, element or property "
                       "line"));
}

TEST(MeshLoaderTest, ReadsAFileOnlyWithTheImporterOfItsExtension) {
  // Found by the mesh fuzzer (tests/fuzz/regressions/mesh/ply_header_in_gltf.gltf.bin, first byte
  // 0x12 = .gltf): a malformed PLY header in a .gltf file. Both glTF importers decline it, and
  // assimp then guessed the format from the content and gave it to its PLY reader, which did not
  // return. collmap's own PLY header check never saw it (the extension is .gltf).
  const test_support::TempFolder dir("mesh_guessed_format");
  const std::string file = fuzz_finding(dir, "ply_header_in_gltf.gltf.bin", "ply.gltf");
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            unreadable(file, "its content is not that of a '.gltf' file"));
  // A well-formed PLY file under a glTF name is refused the same way, not read as PLY.
  const std::string box = dir.write("box.glb", test::ply_box());
  EXPECT_EQ(invalid_message(mesh_spec(box)),
            unreadable(box, "its content is not that of a '.glb' file"));
  EXPECT_EQ(Body::from_spec(mesh_spec(dir.write("box.ply", test::ply_box()))).triangle_count(), 12u);
}

TEST(MeshLoaderTest, RefusesAnObjWithAFaceIndexOutOfRange) {
  // Found by the mesh fuzzer (tests/fuzz/regressions/mesh/obj_group_line_leak.obj.bin, first
  // byte 1 = .obj): the '~' coordinate ends the vertex list early, so a face names a vertex that
  // does not exist; assimp 5.2's OBJ reader throws and leaks the aiMesh of the current group
  // (upstream #4131; suppressed in tests/lsan_suppressions.txt). collmap refuses the file.
  const test_support::TempFolder dir("mesh_obj_group");
  const std::string file = fuzz_finding(dir, "obj_group_line_leak.obj.bin", "group.obj");
  EXPECT_EQ(invalid_message(mesh_spec(file)),
            unreadable(file, "OBJ: vertex index out of range"));
}

TEST(MeshLoaderTest, RefusesColladaIndexListsThatAssimpWouldReadForever) {
  // Found by the mesh fuzzer (tests/fuzz/regressions/mesh/dae_*.dae.bin, first byte 3 = .dae):
  // a character other than a digit or white space in a <p> list sent assimp 5.2's COLLADA reader
  // into a loop allocating until memory ran out (12 GB in 84 s in the Release build).
  const test_support::TempFolder dir("mesh_dae_index");
  const std::string semicolon = fuzz_finding(dir, "dae_p_list_semicolon.dae.bin", "semicolon.dae");
  EXPECT_EQ(invalid_message(mesh_spec(semicolon)),
            unreadable(semicolon,
                       "COLLADA line 8: a <p> element holds ';'; index lists hold only "
                       "non-negative integers"));
  const std::string control = fuzz_finding(dir, "dae_p_control_byte.dae.bin", "control.dae");
  EXPECT_EQ(invalid_message(mesh_spec(control)),
            unreadable(control,
                       "COLLADA line 8: a <p> element holds the byte 0x1a; index lists "
                       "hold only non-negative integers"));
  // The same file with a plain list is read; a fraction or a sign in a <vcount> is refused.
  std::ifstream in(control, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t p = text.find("<p>");
  ASSERT_NE(p, std::string::npos);
  const std::size_t end = text.find("</p>", p);
  const std::string plain = text.substr(0, p) + "<p>0 2 1 0 1 3 0 3 2 1 2 3" + text.substr(end);
  EXPECT_EQ(Body::from_spec(mesh_spec(dir.write("plain.dae", plain))).triangle_count(), 4U);
  std::string polylist = plain;
  const std::string triangles = "<triangles count=\"4\">";
  polylist.replace(polylist.find(triangles), triangles.size(), "<polylist count=\"4\">");
  polylist.replace(polylist.find("</triangles>"), 12, "</polylist>");
  polylist.insert(polylist.find("<p>"), "<vcount>3 3\n3 -3</vcount>");
  const std::string signed_count = dir.write("vcount.dae", polylist);
  EXPECT_EQ(invalid_message(mesh_spec(signed_count)),
            unreadable(signed_count,
                       "COLLADA line 9: a <vcount> element holds '-'; index lists "
                       "hold only non-negative integers"));
}

TEST(MeshLoaderTest, RefusesMoreTrianglesOrBytesThanTheLimits) {
  const test_support::TempFolder dir("mesh_limits");
  const std::string box = dir.write("box.ply", test::ply_box());  // 6 quads: 12 triangles
  internal::MeshLimits limits;
  limits.max_triangles = 12;
  EXPECT_EQ(internal::load_mesh(mesh_spec(box), limits).triangles.size(), 12u);
  limits.max_triangles = 11;
  try {
    internal::load_mesh(mesh_spec(box), limits);
    ADD_FAILURE() << "no InvalidInput for 12 triangles over a limit of 11";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "s.yaml:7: robots[1].shape.file: mesh file '" + box +
                                         "' has more than 11 triangles, the limit for one mesh");
  }
  limits = internal::MeshLimits{};
  limits.max_file_bytes = test::ply_box().size() - 1;
  try {
    internal::load_mesh(mesh_spec(box), limits);
    ADD_FAILURE() << "no InvalidInput for a file over the byte limit";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:7: robots[1].shape.file: mesh file '" + box + "' has " +
                  std::to_string(test::ply_box().size()) + " bytes; the limit is " +
                  std::to_string(test::ply_box().size() - 1));
  }
  // Body's own limits are the documented ones.
  EXPECT_EQ(internal::MeshLimits{}.max_triangles, Body::kMaxMeshTriangles);
  EXPECT_EQ(Body::kMaxMeshTriangles, 500'000u);
  EXPECT_EQ(Body::kMaxMeshFileBytes, 128u << 20);
  EXPECT_EQ(Body::kMaxDenseMeshFileBytes, 32u << 20);
}

TEST(MeshLoaderTest, CountsTheFacesOfStlObjAndPlyFilesBeforeAssimpReadsThem) {
  // Limits below the files' faces: refused with the count read without assimp (the count of
  // triangles after reading would say "has more than").
  const test_support::TempFolder dir("mesh_counts");
  internal::MeshLimits limits;
  limits.max_triangles = 3;
  const auto refused = [&](const std::string& file) {
    try {
      internal::load_mesh(mesh_spec(file), limits);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("(no InvalidInput thrown)");
  };
  const std::string where = "s.yaml:7: robots[1].shape.file: mesh file '";
  const std::string limit = " faces (counted before reading it); the limit for one mesh is 3 "
                            "triangles";
  // PLY: the header's face element (6 quads).
  const std::string ply = dir.write("box.ply", test::ply_box());
  EXPECT_EQ(refused(ply), where + ply + "' holds 6" + limit);
  // OBJ: its face lines.
  const std::string obj = dir.write("quads.obj",
                                    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\n"
                                    "f 1 2 3\nf 1 3 4\nf 1 2 5\nf 2 3 5\n");
  EXPECT_EQ(refused(obj), where + obj + "' holds 4" + limit);
  // ASCII STL: its "endfacet" words.
  std::string ascii = "solid t\n";
  for (int i = 0; i < 4; ++i) {
    ascii += "facet normal 0 0 1\nouter loop\nvertex 0 0 " + std::to_string(i) +
             "\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  }
  ascii += "endsolid t\n";
  const std::string stl = dir.write("four.stl", ascii);
  EXPECT_EQ(refused(stl), where + stl + "' holds 4" + limit);
  // Binary STL: the count of its header (the size matches 84 + 50 per triangle).
  std::string binary(80, '\0');
  const std::uint32_t n = 5;
  binary.append(reinterpret_cast<const char*>(&n), 4);
  binary.append(50 * n, '\0');
  const std::string bin = dir.write("five.stl", binary);
  EXPECT_EQ(refused(bin), where + bin + "' holds 5" + limit);
  // At the limit they are read.
  limits.max_triangles = 4;
  EXPECT_EQ(internal::load_mesh(mesh_spec(obj), limits).triangles.size(), 4u);
}

TEST(MeshLoaderTest, HoldsFormatsOtherThanStlToASmallerByteLimit) {
  // A few of their bytes can make a triangle.
  const test_support::TempFolder dir("mesh_dense");
  const std::string gltf = dir.write("t.gltf", test::gltf_tetrahedron());
  internal::MeshLimits limits;
  limits.max_dense_file_bytes = test::gltf_tetrahedron().size() - 1;
  try {
    internal::load_mesh(mesh_spec(gltf), limits);
    ADD_FAILURE() << "no InvalidInput thrown";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.yaml:7: robots[1].shape.file: mesh file '" + gltf + "' has " +
                  std::to_string(test::gltf_tetrahedron().size()) +
                  " bytes; the limit for a '.gltf' file is " +
                  std::to_string(test::gltf_tetrahedron().size() - 1) +
                  " (a few of its bytes can make a triangle)");
  }
  limits.max_dense_file_bytes = test::gltf_tetrahedron().size();
  EXPECT_EQ(internal::load_mesh(mesh_spec(gltf), limits).triangles.size(), 4u);
}

}  // namespace
}  // namespace collmap::shapes
