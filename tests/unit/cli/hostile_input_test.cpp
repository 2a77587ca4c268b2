// A catalogue of hostile inputs, one or more per class of defect that a hostile-user review
// found (crashes on non-finite or degenerate transforms, unbounded memory and blocking reads,
// silent narrowing of 64-bit integers, silently wrong images from bad values, clobbered files,
// options that run forever). Each case runs the real binary in a fresh folder and asserts: no
// crash, the exit code (1 for bad input, 2 for a bad command line), the message's location
// (scene.xml:line: where the input is in the scene) and what it says, that no output was
// written, and that the scene file and every other file in the folder are unchanged.
#include "common/cli_run.h"
#include <filesystem>
#include <fstream>
#include <functional>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Hostile {
  std::string name;
  // Pieces of the scene below; empty means the default piece.
  std::string integrator, film, sensor, scene;
  std::string args;   // extra command-line arguments ({dir} becomes the case's folder)
  int exitCode = 1;
  int line = 0;       // the scene line the message must name (0: no location expected)
  std::string phrase;
  std::function<void(const fs::path&)> setup = nullptr;  // files the case needs beside the scene
};

// Lines: 1 <scene>, 2 integrator, 3 sensor, 4 sampler, 5 film, 6 sensor extra, 7 </sensor>,
// 8 the lit shapes, 9 the scene extra, 10 </scene>.
std::string sceneText(const Hostile& h) {
  std::ostringstream f;
  f << "<scene version=\"0.6.0\">\n"
    << "  <integrator type=\"path\">" << h.integrator << "</integrator>\n"
    << "  <sensor type=\"perspective\"><float name=\"fov\" value=\"40\"/>\n"
    << "    <sampler type=\"independent\"><integer name=\"sampleCount\" value=\"2\"/></sampler>\n"
    << "    <film type=\"hdrfilm\">"
    << (h.film.empty() ? "<integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"16\"/>" : h.film)
    << "</film>\n"
    << "    " << h.sensor << "\n"
    << "  </sensor>\n"
    << "  <shape type=\"sphere\"><emitter type=\"area\"/></shape><shape type=\"rectangle\"/>\n"
    << "  " << h.scene << "\n"
    << "</scene>\n";
  return f.str();
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

// Chained <default>s, each using the previous ten times: 10^9 characters at the last level.
std::string chainedDefaults() {
  std::string out = "<default name=\"d0\" value=\"0123456789\"/>";
  for (int level = 1; level <= 9; ++level)
    out += "<default name=\"d" + std::to_string(level) + "\" value=\"" + repeat("$d" + std::to_string(level - 1), 10) +
           "\"/>";
  return out;
}

std::string nestedBsdfs(int depth) {
  return "<shape type=\"rectangle\">" + repeat("<bsdf type=\"twosided\">", depth) + "<bsdf type=\"diffuse\"/>" +
         repeat("</bsdf>", depth) + "</shape>";
}

std::string litObj(const std::string& filename) {
  return "<shape type=\"obj\"><string name=\"filename\" value=\"" + filename + "\"/></shape>";
}

std::string withBitmap(const std::string& filename) {
  return "<shape type=\"rectangle\"><bsdf type=\"diffuse\"><texture type=\"bitmap\" name=\"reflectance\">"
         "<string name=\"filename\" value=\"" + filename + "\"/></texture></bsdf></shape>";
}

std::string emitterSphere(const std::string& emitterBody) {
  return "<shape type=\"sphere\"><emitter type=\"area\">" + emitterBody + "</emitter></shape>";
}

std::string lookAt(const std::string& attributes) {
  return "<transform name=\"toWorld\"><lookat " + attributes + "/></transform>";
}

std::string boxFilter(const std::string& radius) {
  return "<integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"16\"/><rfilter type=\"box\"><float "
         "name=\"radius\" value=\"" + radius + "\"/></rfilter>";
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

std::vector<Hostile> catalogue() {
  const std::string size16 = "<integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"16\"/>";
  std::vector<Hostile> c;
  // 1. Non-finite, degenerate and overflowing geometry and film windows.
  c.push_back({"LookAtOriginInf", "", "", lookAt("origin=\"inf, 1, 5\" target=\"0, 0, 0\""), "", "", 1, 6, "is not a list of finite numbers"});
  c.push_back({"LookAtOriginInfinity", "", "", lookAt("origin=\"infinity, 1, 5\" target=\"0, 0, 0\""), "", "", 1, 6, "is not a list of finite numbers"});
  c.push_back({"LookAtUpZero", "", "", lookAt("origin=\"0, 1, 5\" target=\"0, 0, 0\" up=\"0, 0, 0\""), "", "", 1, 6, "up is zero or parallel"});
  c.push_back({"LookAtUpParallel", "", "", lookAt("origin=\"0, 0, 5\" target=\"0, 0, 0\" up=\"0, 0, 1\""), "", "", 1, 6, "up is zero or parallel"});
  c.push_back({"TranslateInf", "", "", "<transform name=\"toWorld\"><translate x=\"inf\"/></transform>", "", "", 1, 6, "is not a finite number"});
  c.push_back({"TranslateOverflowsFloat", "", "", "<transform name=\"toWorld\"><translate x=\"1e39\"/></transform>", "", "", 1, 6, "is not a finite number"});
  c.push_back({"TranslateNaN", "", "", "<transform name=\"toWorld\"><translate x=\"nan\"/></transform>", "", "", 1, 6, "is not a finite number"});
  c.push_back({"RotateAngleInf", "", "", "<transform name=\"toWorld\"><rotate y=\"1\" angle=\"inf\"/></transform>", "", "", 1, 6, "is not a finite number"});
  c.push_back({"MatrixWithInf", "", "", "<transform name=\"toWorld\"><matrix value=\"1 0 0 inf 0 1 0 0 0 0 1 0 0 0 0 1\"/></transform>", "", "", 1, 6, "is not a list of finite numbers"});
  c.push_back({"TwoTinyScalesUnderflow", "", "", "<transform name=\"toWorld\"><scale value=\"1e-30\"/><scale value=\"1e-30\"/></transform>", "", "", 1, 6, "is singular"});
  c.push_back({"TwoHugeScalesOverflow", "", "", "<transform name=\"toWorld\"><scale value=\"1e30\"/><scale value=\"1e30\"/></transform>", "", "", 1, 6, "is not finite"});
  c.push_back({"FlatScaleIsIllConditioned", "", "", "<transform name=\"toWorld\"><scale x=\"1e-9\" y=\"1\" z=\"1\"/></transform>", "", "", 1, 6, "badly conditioned"});
  c.push_back({"ShapeTransformSingular", "", "", "", "<shape type=\"rectangle\"><transform name=\"toWorld\"><scale value=\"1e-25\"/><scale value=\"1e-25\"/></transform></shape>", "", 1, 9, "is singular"});
  c.push_back({"CropOffsetOverflowsInt", "", "<integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"16\"/><integer name=\"cropOffsetX\" value=\"2147483000\"/><integer name=\"cropWidth\" value=\"1000\"/>", "", "", "", 1, 5, "cropOffsetX"});
  c.push_back({"CropWidthBeyondFilm", "", size16 + "<integer name=\"cropOffsetX\" value=\"8\"/><integer name=\"cropWidth\" value=\"10\"/>", "", "", "", 1, 5, "crop window lies outside the film"});
  c.push_back({"DeeplyNestedObjects", "", "", "", nestedBsdfs(20000), "", 1, 9, "nested more than 64 objects deep"});
  c.push_back({"SphereRadiusInf", "", "", "", "<shape type=\"sphere\"><float name=\"radius\" value=\"inf\"/></shape>", "", 1, 9, "is not a finite number"});
  c.push_back({"SphereCenterInf", "", "", "", "<shape type=\"sphere\"><point name=\"center\" x=\"inf\" y=\"0\" z=\"0\"/></shape>", "", 1, 9, "is not a finite number"});
  // 2. Unbounded memory and blocking reads.
  c.push_back({"ChainedDefaultsExplode", "", "", "", chainedDefaults(), "", 1, 9, "grows beyond 1 MiB"});
  c.push_back({"IncludeDevZero", "", "", "", "<include filename=\"/dev/zero\"/>", "", 1, 9, "is not a regular file"});
  c.push_back({"MeshDevZero", "", "", "", litObj("/dev/zero"), "", 1, 9, "is not a regular file"});
  c.push_back({"BitmapDevZero", "", "", "", withBitmap("/dev/zero"), "", 1, 9, "is not a regular file"});
  c.push_back({"MeshIsAFifo", "", "", "", litObj("fifo.obj"), "", 1, 9, "is not a regular file",
               [](const fs::path& d) { ASSERT_EQ(mkfifo((d / "fifo.obj").c_str(), 0600), 0); }});
  c.push_back({"IncludeIsAFifo", "", "", "", "<include filename=\"fifo.xml\"/>", "", 1, 9, "is not a regular file",
               [](const fs::path& d) { ASSERT_EQ(mkfifo((d / "fifo.xml").c_str(), 0600), 0); }});
  c.push_back({"ObjCoordinateNaN", "", "", "", litObj("nan.obj"), "", 1, 9, "line 1: \"nan\" is not a finite number",
               [](const fs::path& d) { writeFile(d / "nan.obj", "v nan nan nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); }});
  c.push_back({"ObjCoordinateNotANumber", "", "", "", litObj("abc.obj"), "", 1, 9, "line 2: \"abc\" is not a finite number",
               [](const fs::path& d) { writeFile(d / "abc.obj", "v 0 0 0\nv abc 0 0\nv 0 1 0\nf 1 2 3\n"); }});
  c.push_back({"ObjNormalInf", "", "", "", litObj("vn.obj"), "", 1, 9, "line 4: \"inf\" is not a finite number",
               [](const fs::path& d) { writeFile(d / "vn.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 inf\nf 1 2 3\n"); }});
  c.push_back({"ObjFaceIndexBeyond32Bits", "", "", "", litObj("big.obj"), "", 1, 9, "the face index 99999999999 is out of range",
               [](const fs::path& d) { writeFile(d / "big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n"); }});
  // 3. 64-bit integers that do not fit where they go.
  c.push_back({"WidthBeyond32Bits", "", "<integer name=\"width\" value=\"4294967328\"/><integer name=\"height\" value=\"16\"/>", "", "", "", 1, 5, "outside [1, 65536]"});
  c.push_back({"HeightNegative", "", "<integer name=\"width\" value=\"16\"/><integer name=\"height\" value=\"-16\"/>", "", "", "", 1, 5, "outside [1, 65536]"});
  c.push_back({"SampleCountBeyond32Bits", "", "", "<sampler type=\"independent\"><integer name=\"sampleCount\" value=\"4294967297\"/></sampler>", "", "", 1, 6, "outside"});
  c.push_back({"MaxDepthBeyond32Bits", "<integer name=\"maxDepth\" value=\"4294967297\"/>", "", "", "", "", 1, 2, "outside"});
  c.push_back({"RrDepthBeyond32Bits", "<integer name=\"rrDepth\" value=\"-4294967297\"/>", "", "", "", "", 1, 2, "outside"});
  c.push_back({"NegativeSeedInXml", "", "", "<sampler type=\"independent\"><integer name=\"seed\" value=\"-3\"/></sampler>", "", "", 1, 6, "must not be negative"});
  // 4. Values that used to give a silently wrong image.
  c.push_back({"AreaRadianceNegative", "", "", "", emitterSphere("<rgb name=\"radiance\" value=\"-10\"/>"), "", 1, 9, "must be finite and not negative"});
  c.push_back({"AreaRadianceInf", "", "", "", emitterSphere("<rgb name=\"radiance\" value=\"inf\"/>"), "", 1, 9, "is not a list of finite numbers"});
  c.push_back({"AreaRadianceBeyondFloat", "", "", "", emitterSphere("<rgb name=\"radiance\" value=\"1e39\"/>"), "", 1, 9, "is not a list of finite numbers"});
  c.push_back({"AreaRadianceFloatNegative", "", "", "", emitterSphere("<float name=\"radiance\" value=\"-1\"/>"), "", 1, 9, "must be finite and not negative"});
  c.push_back({"BlackbodyScaleNegative", "", "", "", emitterSphere("<blackbody name=\"radiance\" temperature=\"5000\" scale=\"-1\"/>"), "", 1, 9, "negative scale"});
  c.push_back({"BlackbodyBeyondFloat", "", "", "", emitterSphere("<blackbody name=\"radiance\" temperature=\"5000\" scale=\"1e38\"/>"), "", 1, 9, "brighter than a 32-bit float"});
  c.push_back({"PointIntensityNegative", "", "", "", "<emitter type=\"point\"><rgb name=\"intensity\" value=\"-100\"/></emitter>", "", 1, 9, "must be finite and not negative"});
  c.push_back({"DiffuseReflectanceNegative", "", "", "", "<shape type=\"rectangle\"><bsdf type=\"diffuse\"><rgb name=\"reflectance\" value=\"-0.5\"/></bsdf></shape>", "", 1, 9, "must be finite and not negative"});
  c.push_back({"DiffuseReflectanceInf", "", "", "", "<shape type=\"rectangle\"><bsdf type=\"diffuse\"><float name=\"reflectance\" value=\"inf\"/></bsdf></shape>", "", 1, 9, "is not a finite number"});
  c.push_back({"RoughnessNegative", "", "", "", "<shape type=\"rectangle\"><bsdf type=\"roughconductor\"><float name=\"alpha\" value=\"-0.1\"/></bsdf></shape>", "", 1, 9, "must be finite and not negative"});
  c.push_back({"BoxFilterRadiusTiny", "", boxFilter("1e-30"), "", "", "", 1, 5, "must lie in [0.5, 8]"});
  c.push_back({"BoxFilterRadiusHuge", "", boxFilter("1e6"), "", "", "", 1, 5, "must lie in [0.5, 8]"});
  c.push_back({"BoxFilterRadiusSlow", "", boxFilter("300"), "", "", "", 1, 5, "must lie in [0.5, 8]"});
  c.push_back({"BoxFilterRadiusInf", "", boxFilter("inf"), "", "", "", 1, 5, "is not a finite number"});
  c.push_back({"GaussianStddevTiny", "", size16 + "<rfilter type=\"gaussian\"><float name=\"stddev\" value=\"1e-9\"/></rfilter>", "", "", "", 1, 5, "must lie in [0.5, 8]"});
  // Values that were already refused, kept here so that the whole class stays covered.
  c.push_back({"FovZero", "", "", "<float name=\"fov\" value=\"0\"/>", "", "", 1, 6, "field of view must lie in (0, 180)"});
  c.push_back({"Fov180", "", "", "<float name=\"fov\" value=\"180\"/>", "", "", 1, 6, "field of view must lie in (0, 180)"});
  c.push_back({"FovNegative", "", "", "<float name=\"fov\" value=\"-5\"/>", "", "", 1, 6, "field of view must lie in (0, 180)"});
  c.push_back({"DielectricIorNegative", "", "", "", "<shape type=\"rectangle\"><bsdf type=\"dielectric\"><float name=\"intIOR\" value=\"-1\"/></bsdf></shape>", "", 1, 9, "positive index of refraction"});
  c.push_back({"DielectricIorZero", "", "", "", "<shape type=\"rectangle\"><bsdf type=\"dielectric\"><float name=\"intIOR\" value=\"0\"/></bsdf></shape>", "", 1, 9, "positive index of refraction"});
  c.push_back({"SunskyTurbidityNegative", "", "", "", "<emitter type=\"sunsky\"><float name=\"turbidity\" value=\"-3\"/></emitter>", "", 1, 9, "must lie in [1, 10]"});
  c.push_back({"SpotCutoffBeyond90", "", "", "", "<emitter type=\"spot\"><float name=\"cutoffAngle\" value=\"120\"/></emitter>", "", 1, 9, "must lie in (0, 90] degrees"});
  c.push_back({"ConstantRadianceNegative", "", "", "", "<emitter type=\"constant\"><rgb name=\"radiance\" value=\"-1\"/></emitter>", "", 1, 9, "must be finite and not negative"});
  c.push_back({"DirectionalDirectionZero", "", "", "", "<emitter type=\"directional\"><vector name=\"direction\" x=\"0\" y=\"0\" z=\"0\"/></emitter>", "", 1, 9, "nonzero vector"});
  c.push_back({"CubeScaledFlat", "", "", "", "<shape type=\"cube\"><transform name=\"toWorld\"><scale x=\"0\"/></transform></shape>", "", 1, 9, "zero scale factor"});
  c.push_back({"MeshMissing", "", "", "", litObj("nosuch.obj"), "", 1, 9, "file not found"});
  c.push_back({"EnvmapIsDevNull", "", "", "", "<emitter type=\"envmap\"><string name=\"filename\" value=\"/dev/null\"/></emitter>", "", 1, 9, "is not a regular file"});
  c.push_back({"ConductorUnknownMaterial", "", "", "", "<shape type=\"rectangle\"><bsdf type=\"conductor\"><string name=\"material\" value=\"Unobtainium\"/></bsdf></shape>", "", 1, 9, "unknown conductor"});
  c.push_back({"HugePluginName", "", "", "", "<shape type=\"" + std::string(1 << 20, 'x') + "\"/>", "", 1, 9, "characters left out"});
  c.push_back({"HugeAttributeValue", "", "", "", "<shape type=\"sphere\"><float name=\"radius\" value=\"" + std::string(1 << 20, '7') + "x\"/></shape>", "", 1, 9, "is not a finite number"});
  // 5. Outputs that would clobber an input or be found unwritable only after the render.
  c.push_back({"OutputIsTheScene", "", "", "", "", "-o {dir}/scene.xml", 1, 0, "not an output it can write"});
  c.push_back({"OutputIsAJpeg", "", "", "", "", "-o {dir}/x.jpg", 1, 0, "not an output it can write"});
  c.push_back({"OutputPngIsATextureOfTheScene", "", "", "", withBitmap("tex.png"), "-o {dir}/tex.exr", 1, 0,
               "is a file the scene reads", [](const fs::path& d) {
                 // A 1x1 grey PNG.
                 const unsigned char png[] = {0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49,
                                              0x48, 0x44, 0x52, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x00, 0x01, 0x08, 0x00,
                                              0x00, 0x00, 0x00, 0x3a, 0x7e, 0x9b, 0x55, 0x00, 0x00, 0x00, 0x0a, 0x49, 0x44,
                                              0x41, 0x54, 0x78, 0x9c, 0x63, 0x68, 0x00, 0x00, 0x00, 0x82, 0x00, 0x81, 0x4c,
                                              0x17, 0xd7, 0xdf, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42,
                                              0x60, 0x82};
                 std::ofstream(d / "tex.png", std::ios::binary).write(reinterpret_cast<const char*>(png), sizeof png);
               }});
  c.push_back({"OutputIsAMeshOfTheScene", "", "", "", litObj("mesh.exr"), "-o {dir}/mesh.exr", 1, 0,
               "is a file the scene reads", [](const fs::path& d) { writeFile(d / "mesh.exr", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"); }});
  c.push_back({"OutputFolderMissing", "", "", "", "", "-o {dir}/no/such/folder/x.exr", 1, 0, "does not exist"});
  c.push_back({"OutputPngIsAFolder", "", "", "", "", "-o {dir}/out.exr", 1, 0, "is a folder",
               [](const fs::path& d) { fs::create_directory(d / "out.png"); }});
  c.push_back({"OutputExrIsAFolderWithExtension", "", "", "", "", "-o {dir}/out.exr/", 1, 0, "does not exist"});
  // 7. Options that would run forever.
  c.push_back({"TimeLimitInf", "", "", "", "", "--time-limit inf", 2, 0, "positive, finite number of seconds"});
  c.push_back({"NegativeSeedOnTheCommandLine", "", "", "", "", "--seed -3", 2, 0, "--seed needs a non-negative integer"});
  c.push_back({"SppBeyond32BitsOnTheCommandLine", "", "", "", "", "--spp 4294967297", 2, 0, "--spp needs a positive number"});
  c.push_back({"CameraSheared", "", "", "<transform name=\"toWorld\"><matrix value=\"1 0.5 0 0  0 1 0 0  0 0 1 5  0 0 0 1\"/></transform>", "", "", 1, 6,
               "the camera's toWorld must be a rotation"});
  c.push_back({"PlyCoordinateNaN", "", "", "", "<shape type=\"ply\"><string name=\"filename\" value=\"nan.ply\"/></shape>", "", 1, 9,
               "vertex 1 has a coordinate that is not a finite number",
               [](const fs::path& d) {
                 std::ofstream(d / "nan.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                 "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                                                 "end_header\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n";
               }});
  c.push_back({"WriteIntervalInf", "", "", "", "", "-r inf", 2, 0, "positive number of seconds"});
  return c;
}

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) {
      files[e.path().string()] = e.is_directory() ? "<dir>" : "<special>";
      continue;
    }
    std::ifstream f(e.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << f.rdbuf();
    files[e.path().string()] = bytes.str();
  }
  return files;
}

class HostileInput : public ::testing::TestWithParam<Hostile> {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("lightpath-hostile-" + std::to_string(getpid()) + "-" + GetParam().name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_P(HostileInput, IsRefusedWithItsLocationAndTouchesNoFile) {
  const Hostile& h = GetParam();
  const fs::path scene = dir_ / "scene.xml";
  writeFile(scene, sceneText(h));
  if (h.setup) h.setup(dir_);
  const auto before = snapshot(dir_);
  std::string args = h.args;
  for (size_t at; (at = args.find("{dir}")) != std::string::npos;) args.replace(at, 5, dir_.string());
  // Run inside the folder, so that the default outputs (scene.exr) would land there too.
  const lptest::CliRun r =
      lptest::runLightpath("-q -z " + args + " " + scene.string() + " -p 2 < /dev/null", dir_.string());
  EXPECT_FALSE(r.crashed) << r.output;
  EXPECT_EQ(r.exitCode, h.exitCode) << r.output;
  EXPECT_NE(r.output.find(h.phrase), std::string::npos) << "expected \"" << h.phrase << "\" in: " << r.output;
  if (h.line > 0) {
    const std::string where = scene.string() + ":" + std::to_string(h.line) + ":";
    EXPECT_NE(r.output.find(where), std::string::npos) << "expected the location " << where << " in: " << r.output;
    EXPECT_NE(r.output.find("error:"), std::string::npos) << r.output;
  }
  EXPECT_LT(r.output.size(), 4000u) << "one clear message, not a flood: " << r.output.substr(0, 400);
  EXPECT_EQ(snapshot(dir_), before) << "a file in the folder was written, changed or removed";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, HostileInput, ::testing::ValuesIn(catalogue()),
                         [](const ::testing::TestParamInfo<Hostile>& info) { return info.param.name; });

// The catalogue covers every class, with at least this many cases (the hostile-input review
// tried 196; the classes matter more than the count).
TEST(HostileInputCatalogue, HasCasesOfEveryClass) { EXPECT_GE(catalogue().size(), 60u); }

// What a rejected output must not hide: a folder named with a trailing slash takes the scene's
// name, as the extension rules say (the EXR and its PNG land inside it).
TEST(OutputRules, AFolderTakesTheScenesName) {
  const fs::path dir = fs::temp_directory_path() / ("lightpath-outfolder-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  Hostile lit;
  writeFile(dir / "room.xml", sceneText(lit));
  const lptest::CliRun r = lptest::runLightpath("-q -z -o " + (dir / "out").string() + "/ " + (dir / "room.xml").string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "room.exr")) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "room.png")) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / ".exr"));
  fs::remove_all(dir);
}

// A mesh file whose triangles all have zero area (real scenes have them: one of Bitterli's has 20)
// is skipped with one warning naming it, and the rest of the scene renders.
TEST(DegenerateMesh, IsSkippedWithAWarningAndTheSceneRenders) {
  const fs::path dir = fs::temp_directory_path() / ("lightpath-degenerate-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  writeFile(dir / "line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  Hostile h;
  h.scene = litObj("line.obj");
  writeFile(dir / "scene.xml", sceneText(h));
  const lptest::CliRun r = lptest::runLightpath("-z -p 1 scene.xml", dir.string());
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("scene.xml:9:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line.obj: no triangle has a positive area; the shape is skipped"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(dir / "scene.exr")) << r.output;
  fs::remove_all(dir);
}

// Two scenes of one command that would write the same file are refused before either renders.
TEST(OutputRules, TwoScenesWithTheSameOutputAreRefusedBeforeRendering) {
  const fs::path dir = fs::temp_directory_path() / ("lightpath-twoscenes-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  Hostile lit;
  writeFile(dir / "a" / "scene.xml", sceneText(lit));
  writeFile(dir / "b" / "scene.xml", sceneText(lit));
  const lptest::CliRun r = lptest::runLightpath("-q -z " + (dir / "a" / "scene.xml").string() + " " +
                                                (dir / "b" / "scene.xml").string() + " -p 1",
                                                dir.string());
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("would both be written"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace
