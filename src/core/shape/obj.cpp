// The Wavefront OBJ shape (Mitsuba 0.6 `obj`). tinyobjloader parses the text; this file turns
// every face of every object and group into one indexed triangle mesh.
#include "core/interrupt.h"
#include "core/log.h"
#include "core/plugin/builtin.h"
#include "core/file_cache.h"
#include "core/shape/mesh_util.h"
#include "core/xml/paths.h"
#include <tiny_obj_loader.h>
#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <istream>
#include <streambuf>
#include <unordered_map>

namespace lp {

namespace {

// One OBJ corner: indices into the file's v, vn and vt lists (-1 when absent).
struct CornerKey {
  int position, normal, uv;
  bool operator==(const CornerKey& o) const { return position == o.position && normal == o.normal && uv == o.uv; }
};
struct CornerKeyHash {
  size_t operator()(const CornerKey& k) const {
    uint64_t h = uint64_t(uint32_t(k.position)) * 0x9E3779B97F4A7C15ull;
    h ^= (uint64_t(uint32_t(k.normal)) + 0x632BE59BD9B4E019ull) * 0xBF58476D1CE4E5B9ull;
    h ^= (uint64_t(uint32_t(k.uv)) + 0x94D049BB133111EBull) * 0x94D049BB133111EBull;
    return size_t(h ^ (h >> 31));
  }
};

// tinyobjloader reads a coordinate it cannot parse ("abc", "nan") as 0, so a broken file would
// load as a wrong mesh. Every number of the v, vn and vt lines is checked here first: each
// token must be a finite number that a 32-bit float holds.
void checkVertexLines(const Properties& props, const std::string& path, const std::string& text) {
  size_t lineNumber = 0;
  for (size_t start = 0; start < text.size();) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if ((++lineNumber & 0xFFFF) == 0) throwIfInterrupted();
    const char* p = text.data() + start;
    const char* stop = text.data() + end;
    while (p < stop && (*p == ' ' || *p == '\t')) ++p;
    const bool vertexLine = stop - p > 2 && p[0] == 'v' && (p[1] == ' ' || p[1] == '\t' ||
                                                            ((p[1] == 'n' || p[1] == 't') && (p[2] == ' ' || p[2] == '\t')));
    const bool faceLine = stop - p > 1 && p[0] == 'f' && (p[1] == ' ' || p[1] == '\t');
    if (faceLine) {
      // tinyobjloader keeps indices in an int: one beyond it would wrap to another vertex.
      // Digits are accumulated by hand (this scan runs over every face of every mesh).
      for (const char* q = p + 1; q < stop;) {
        if (*q < '0' || *q > '9') {
          ++q;
          continue;
        }
        const char* first = q;
        uint64_t index = 0;
        while (q < stop && *q >= '0' && *q <= '9' && index <= uint64_t(INT32_MAX)) index = index * 10 + uint64_t(*q++ - '0');
        if (index > uint64_t(INT32_MAX)) {
          while (q < stop && *q >= '0' && *q <= '9') ++q;
          failMeshFile(props, path, "line " + std::to_string(lineNumber) + ": the face index " +
                                        std::string(first, size_t(std::min<ptrdiff_t>(q - first, 40))) + " is out of range");
        }
      }
    }
    if (vertexLine) {
      p += p[1] == ' ' || p[1] == '\t' ? 1 : 2;
      for (;;) {
        while (p < stop && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
        if (p >= stop) break;
        const char* tokenEnd = p;
        while (tokenEnd < stop && *tokenEnd != ' ' && *tokenEnd != '\t' && *tokenEnd != '\r') ++tokenEnd;
        double v = 0;
        const char* number = *p == '+' ? p + 1 : p;  // from_chars takes no leading '+'
        const auto [parsedEnd, ec] = std::from_chars(number, tokenEnd, v);
        if (ec != std::errc() || parsedEnd != tokenEnd || !(std::abs(v) <= 3.4028234663852886e38))
          failMeshFile(props, path, "line " + std::to_string(lineNumber) + ": \"" +
                                        std::string(p, size_t(std::min<ptrdiff_t>(tokenEnd - p, 40))) +
                                        "\" is not a finite number");
        p = tokenEnd;
      }
    }
    start = end + 1;
  }
}

std::string indexError(const char* what, int index, size_t available) {
  // tinyobjloader has already turned 1-based and negative (relative) indices into 0-based ones.
  return std::string("a face refers to ") + what + " " + std::to_string(int64_t(index) + 1) + " (1-based), but the file defines " +
         std::to_string(available);
}

// What the file alone decides (with flipTexCoords): the same for every shape that names it.
struct ParsedObj {
  TriangleMesh mesh;
  std::vector<uint32_t> positionIds;  // the file's v index of each mesh vertex
  bool someFacesWithoutNormals = false;  // some, not all, corners had normals: they were dropped
};

ParsedObj parseObj(const Properties& props, const std::string& path, bool flipTexCoords) {
  const std::string text = readMeshFile(props, path);
  checkVertexLines(props, path, text);
  // tinyobjloader reads from a stream: one over the text already in memory, not a copy of it,
  // handed out 1 MiB at a time so that an interrupt is seen while it parses: the stream then
  // ends early, and the partial mesh is dropped below.
  struct TextBuffer : std::streambuf {
    explicit TextBuffer(const std::string& t) : next(t.data()), end(t.data() + t.size()) {}
    int_type underflow() override {
      if (interruptRequested()) interrupted = true;
      if (interrupted || next == end) return traits_type::eof();
      char* begin = const_cast<char*>(next);  // only read: the get area of an input stream
      next += std::min<size_t>(size_t(end - next), size_t(1) << 20);
      setg(begin, begin, const_cast<char*>(next));
      return traits_type::to_int_type(*begin);
    }
    const char *next, *end;
    bool interrupted = false;
  } buffer(text);
  std::istream in(&buffer);
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warning, error;
  // No material reader: .mtl files are not read. No triangulation: faces are fanned below.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warning, &error, &in, nullptr,
                                   /*triangulate=*/false, /*default_vcols_fallback=*/false);
  if (buffer.interrupted) throw Interrupted();
  if (in.bad()) failMeshFile(props, path, "reading the file failed");
  if (!ok) failMeshFile(props, path, "not a valid OBJ file: " + (error.empty() ? std::string("parse error") : error));

  const size_t positionCount = attrib.vertices.size() / 3, normalCount = attrib.normals.size() / 3,
               uvCount = attrib.texcoords.size() / 2;
  ParsedObj parsed;
  TriangleMesh& mesh = parsed.mesh;
  std::vector<uint32_t>& positionIds = parsed.positionIds;
  std::unordered_map<CornerKey, uint32_t, CornerKeyHash> vertexOf;
  bool anyUV = false;
  size_t cornersWithNormal = 0, cornerCount = 0;

  auto addCorner = [&](const tinyobj::index_t& idx) -> uint32_t {
    if (idx.vertex_index < 0 || idx.normal_index < -1 || idx.texcoord_index < -1)
      failMeshFile(props, path, "a face has a relative (negative) index that points before the first entry");
    if (size_t(idx.vertex_index) >= positionCount)
      failMeshFile(props, path, indexError("vertex", idx.vertex_index, positionCount));
    if (idx.normal_index >= 0 && size_t(idx.normal_index) >= normalCount)
      failMeshFile(props, path, indexError("normal", idx.normal_index, normalCount));
    if (idx.texcoord_index >= 0 && size_t(idx.texcoord_index) >= uvCount)
      failMeshFile(props, path, indexError("texture coordinate", idx.texcoord_index, uvCount));
    ++cornerCount;
    if (idx.normal_index >= 0) ++cornersWithNormal;
    const CornerKey key{idx.vertex_index, idx.normal_index, idx.texcoord_index};
    auto [it, inserted] = vertexOf.emplace(key, uint32_t(mesh.positions.size()));
    if (!inserted) return it->second;
    const float* p = &attrib.vertices[3 * size_t(idx.vertex_index)];
    mesh.positions.emplace_back(p[0], p[1], p[2]);
    positionIds.push_back(uint32_t(idx.vertex_index));
    if (idx.normal_index >= 0) {
      const float* n = &attrib.normals[3 * size_t(idx.normal_index)];
      mesh.normals.emplace_back(n[0], n[1], n[2]);
    } else {
      mesh.normals.emplace_back(0.f);
    }
    if (idx.texcoord_index >= 0) {
      const float* t = &attrib.texcoords[2 * size_t(idx.texcoord_index)];
      mesh.uvs.emplace_back(t[0], flipTexCoords ? 1.f - t[1] : t[1]);
      anyUV = true;
    } else {
      mesh.uvs.emplace_back(0.f);
    }
    return it->second;
  };

  for (const auto& shape : shapes) {
    const auto& faces = shape.mesh;
    size_t first = 0;
    for (size_t f = 0; f < faces.num_face_vertices.size(); ++f) {
      const size_t n = faces.num_face_vertices[f];
      if (first + n > faces.indices.size()) failMeshFile(props, path, "inconsistent face data");
      // Polygons become fans around their first corner (Mitsuba assumes convex polygons too).
      for (size_t k = 1; k + 1 < n; ++k) {
        const tinyobj::index_t& a = faces.indices[first];
        const tinyobj::index_t& b = faces.indices[first + k];
        const tinyobj::index_t& c = faces.indices[first + k + 1];
        // Triangles repeating a position are dropped before they create vertices.
        if (a.vertex_index == b.vertex_index || b.vertex_index == c.vertex_index || a.vertex_index == c.vertex_index)
          continue;
        const uint32_t ia = addCorner(a), ib = addCorner(b), ic = addCorner(c);
        mesh.indices.insert(mesh.indices.end(), {ia, ib, ic});
      }
      first += n;
    }
  }
  if (!anyUV) mesh.uvs.clear();
  if (cornersWithNormal < cornerCount) {
    parsed.someFacesWithoutNormals = cornersWithNormal > 0;
    mesh.normals.clear();
  }
  if (mesh.indices.empty()) failMeshFile(props, path, "the file contains no faces");
  return parsed;
}

TriangleMesh loadObj(const Properties& props) {
  const std::string path = resolvePath(props, "filename");
  const bool flipTexCoords = props.getBool("flipTexCoords", true);
  // Accepted for old scenes: every group is merged into one shape, and materials come from the
  // scene, so these change nothing here.
  props.markRead("collapse");
  props.markRead("loadMaterials");
  // One parse per file and flipTexCoords while the scene builds (file_cache.h); the rest
  // depends on this shape's own settings (faceNormals, maxSmoothAngle, toWorld).
  const auto parsed = cachedLoad<ParsedObj>(std::string("obj\n") + (flipTexCoords ? "flip\n" : "keep\n") + path,
                                            [&] { return parseObj(props, path, flipTexCoords); });
  if (parsed->someFacesWithoutNormals)
    logWarning(props.location("filename"), path + ": only some faces have vertex normals; generating all of them instead");
  TriangleMesh mesh = parsed->mesh;
  finishMeshFromFile(props, path, mesh, parsed->positionIds);
  return mesh;
}

}  // namespace

// Mitsuba 0.6 `obj`: a Wavefront OBJ file as one triangle mesh.
class ObjShape : public MeshShape {
 public:
  explicit ObjShape(const Properties& props) : MeshShape(props, loadObj(props), "obj") {}
};

LP_REGISTER_BUILTIN(Shape, "obj", ObjShape,
                    "Wavefront OBJ mesh: all objects and groups of the file form one shape.\n"
                    "- filename (string, required): the .obj file, relative to the scene file\n"
                    "- faceNormals (boolean, false): use face normals (faceted look), dropping vertex normals\n"
                    "- maxSmoothAngle (float, unset): rebuild vertex normals, smoothing only across edges "
                    "whose faces bend by at most this many degrees\n"
                    "- flipNormals (boolean, false): flip geometric and shading normals\n"
                    "- flipTexCoords (boolean, true): use 1 - v as the vertical texture coordinate\n"
                    "- toWorld (transform, identity): object-to-world transform\n"
                    "- collapse, loadMaterials (boolean): accepted and ignored");

}  // namespace lp
