// Mitsuba's `serialized` mesh format, versions 3 and 4, as documented in the Mitsuba manuals
// (little endian throughout):
//   uint16 0x041C, uint16 version, then a zlib stream holding
//   uint32 flags (0x0001 normals, 0x0002 uvs, 0x0008 colours, 0x0010 face normals,
//                 0x1000 single precision, 0x2000 double precision),
//   [version 4: the shape's name, a NUL-terminated UTF-8 string],
//   uint64 vertex count, uint64 triangle count, positions (xyz), normals (xyz), uvs (uv),
//   colours (rgb) in float or double, then three indices per triangle (uint32; uint64 when the
//   vertex count exceeds 2^32 - 1).
// Several meshes are concatenated, each with its own header and zlib stream; the file ends with
// the offset of every mesh (uint64 in version 4, uint32 in version 3) and a uint32 mesh count.
#include "core/interrupt.h"
#include "core/plugin/builtin.h"
#include "core/shape/mesh_util.h"
#include "core/xml/paths.h"
#include <cstring>
#include <functional>
#include <zlib.h>

namespace lp {

namespace {

constexpr uint16_t SerializedMagic = 0x041C;
enum SerializedFlags : uint32_t {
  HasNormals = 0x0001,
  HasTexCoords = 0x0002,
  HasColors = 0x0008,
  UseFaceNormals = 0x0010,
  DoublePrecision = 0x2000,
};

using Fail = std::function<void(const std::string&)>;

template <typename T>
T readLittleEndian(const unsigned char* p) {
  uint64_t v = 0;
  for (size_t i = 0; i < sizeof(T); ++i) v |= uint64_t(p[i]) << (8 * i);
  return T(v);
}

// Pulls decompressed bytes from one zlib stream inside the file.
class Inflater {
 public:
  Inflater(const std::string& bytes, size_t offset, Fail fail) : fail_(std::move(fail)) {
    std::memset(&z_, 0, sizeof(z_));
    if (inflateInit(&z_) != Z_OK) fail_("zlib could not be initialised");
    z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + offset));
    z_.avail_in = uInt(std::min<size_t>(bytes.size() - offset, UINT32_MAX));
  }
  ~Inflater() { inflateEnd(&z_); }
  Inflater(const Inflater&) = delete;
  Inflater& operator=(const Inflater&) = delete;

  void read(void* dst, size_t size) {
    z_.next_out = static_cast<Bytef*>(dst);
    while (size > 0) {
      const uInt chunk = uInt(std::min<size_t>(size, 1u << 30));
      z_.avail_out = chunk;
      const int status = inflate(&z_, Z_NO_FLUSH);
      const size_t produced = chunk - z_.avail_out;
      size -= produced;
      if (size == 0) break;
      if (status == Z_STREAM_END) fail_("the compressed mesh data ends early (corrupt file?)");
      if (status != Z_OK) fail_(status == Z_BUF_ERROR ? "the compressed mesh data is truncated"
                                                      : "the compressed mesh data is corrupt");
    }
  }
  template <typename T>
  T read() {
    unsigned char raw[sizeof(T)];
    read(raw, sizeof(T));
    return readLittleEndian<T>(raw);
  }
  // Decompresses to the end of the stream, so that truncation and checksum errors show.
  void finish() {
    unsigned char scratch[4096];
    for (;;) {
      z_.next_out = scratch;
      z_.avail_out = sizeof(scratch);
      const int status = inflate(&z_, Z_NO_FLUSH);
      if (status == Z_STREAM_END) return;
      if (status != Z_OK) fail_(status == Z_BUF_ERROR ? "the compressed mesh data is truncated"
                                                      : "the compressed mesh data is corrupt");
    }
  }

 private:
  z_stream z_;
  Fail fail_;
};

// Reads `count` groups of `dim` reals in float or double, chunk by chunk, so that a corrupt
// count cannot allocate more memory than the stream really holds.
std::vector<float> readReals(Inflater& in, uint64_t count, int dim, bool doublePrecision) {
  std::vector<float> out;
  const uint64_t total = count * uint64_t(dim);
  const size_t size = doublePrecision ? 8 : 4;
  std::vector<unsigned char> chunk;
  for (uint64_t done = 0; done < total;) {
    throwIfInterrupted();  // Ctrl-C inside a file of millions, between chunks of 65536 values
    const size_t n = size_t(std::min<uint64_t>(total - done, 1u << 16));
    chunk.resize(n * size);
    in.read(chunk.data(), chunk.size());
    for (size_t i = 0; i < n; ++i) {
      if (doublePrecision) {
        const uint64_t bits = readLittleEndian<uint64_t>(&chunk[8 * i]);
        double v;
        std::memcpy(&v, &bits, 8);
        out.push_back(float(v));
      } else {
        const uint32_t bits = readLittleEndian<uint32_t>(&chunk[4 * i]);
        float v;
        std::memcpy(&v, &bits, 4);
        out.push_back(v);
      }
    }
    done += n;
  }
  return out;
}

// Where mesh `shapeIndex` starts, from the table at the end of the file.
size_t shapeOffset(const std::string& bytes, uint16_t version, int64_t shapeIndex, const Fail& fail) {
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  const size_t size = bytes.size();
  const uint32_t count = readLittleEndian<uint32_t>(data + size - 4);
  if (uint64_t(shapeIndex) >= count)
    fail("shapeIndex " + std::to_string(shapeIndex) + " is out of range: the file holds " + std::to_string(count) +
         (count == 1 ? " mesh" : " meshes"));
  const size_t entry = version == 4 ? 8 : 4;
  if (uint64_t(count) * entry + 4 > size) fail("the table of mesh offsets at the end of the file is truncated");
  const unsigned char* slot = data + size - 4 - entry * (count - uint64_t(shapeIndex));
  const uint64_t offset = version == 4 ? readLittleEndian<uint64_t>(slot) : readLittleEndian<uint32_t>(slot);
  if (offset + 4 > size - 4 - entry * uint64_t(count))
    fail("mesh " + std::to_string(shapeIndex) + " has an offset outside the file");
  if (readLittleEndian<uint16_t>(data + offset) != SerializedMagic ||
      readLittleEndian<uint16_t>(data + offset + 2) != version)
    fail("mesh " + std::to_string(shapeIndex) + " does not start with a serialized header (corrupt offset table?)");
  return size_t(offset);
}

TriangleMesh loadSerialized(const Properties& props) {
  const std::string path = resolvePath(props, "filename");
  const int64_t shapeIndex = props.getInt("shapeIndex", 0);
  if (shapeIndex < 0) props.fail("shapeIndex", "must be 0 or more, not " + std::to_string(shapeIndex));
  const Fail fail = [&](const std::string& message) { failMeshFile(props, path, message); };
  const std::string bytes = readMeshFile(props, path);
  const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
  if (bytes.size() < 4) fail("the file is too short to be a serialized mesh");
  if (readLittleEndian<uint16_t>(data) != SerializedMagic) fail("not a Mitsuba serialized mesh (bad header)");
  const uint16_t version = readLittleEndian<uint16_t>(data + 2);
  if (version != 3 && version != 4)
    fail("unsupported serialized format version " + std::to_string(version) + " (3 and 4 are supported)");
  // Like Mitsuba, the first mesh is read without consulting the table at the end.
  const size_t offset = shapeIndex == 0 ? 0 : shapeOffset(bytes, version, shapeIndex, fail);

  Inflater in(bytes, offset + 4, fail);
  const uint32_t flags = in.read<uint32_t>();
  if (version == 4) {
    std::string name;  // the shape's name; lightpath names shapes by their id instead
    for (char c; (c = char(in.read<uint8_t>())) != 0;)
      if (name.size() < 65536) name += c;
      else fail("the shape name is not terminated");
  }
  const uint64_t vertexCount = in.read<uint64_t>(), triangleCount = in.read<uint64_t>();
  if (vertexCount == 0 || triangleCount == 0) fail("the mesh has no vertices or no triangles");
  if (vertexCount > UINT32_MAX) fail("meshes with more than 2^32 - 1 vertices (64-bit indices) are not supported");
  const bool doublePrecision = (flags & DoublePrecision) != 0;

  TriangleMesh mesh;
  const std::vector<float> positions = readReals(in, vertexCount, 3, doublePrecision);
  for (size_t i = 0; i < positions.size(); i += 3) mesh.positions.emplace_back(positions[i], positions[i + 1], positions[i + 2]);
  if (flags & HasNormals) {
    const std::vector<float> normals = readReals(in, vertexCount, 3, doublePrecision);
    for (size_t i = 0; i < normals.size(); i += 3) mesh.normals.emplace_back(normals[i], normals[i + 1], normals[i + 2]);
  }
  if (flags & HasTexCoords) {
    const std::vector<float> uvs = readReals(in, vertexCount, 2, doublePrecision);
    for (size_t i = 0; i < uvs.size(); i += 2) mesh.uvs.emplace_back(uvs[i], uvs[i + 1]);
  }
  if (flags & HasColors) readReals(in, vertexCount, 3, doublePrecision);  // not used
  // uint32 indices (the vertex count is below 2^32, checked above), read in bounded chunks.
  std::vector<unsigned char> chunk;
  for (uint64_t done = 0, total = 3 * triangleCount; done < total;) {
    const size_t n = size_t(std::min<uint64_t>(total - done, 1u << 16));
    chunk.resize(4 * n);
    in.read(chunk.data(), chunk.size());
    for (size_t i = 0; i < n; ++i) mesh.indices.push_back(readLittleEndian<uint32_t>(&chunk[4 * i]));
    done += n;
  }
  in.finish();
  finishMeshFromFile(props, path, mesh, {}, (flags & UseFaceNormals) != 0);
  return mesh;
}

}  // namespace

// Mitsuba 0.6 `serialized`: one mesh of a (possibly multi-mesh) .serialized file.
class SerializedShape : public MeshShape {
 public:
  explicit SerializedShape(const Properties& props) : MeshShape(props, loadSerialized(props), "serialized") {}
};

LP_REGISTER_BUILTIN(Shape, "serialized", SerializedShape,
                    "Mitsuba serialized mesh (versions 3 and 4, zlib-compressed).\n"
                    "- filename (string, required): the .serialized file, relative to the scene file\n"
                    "- shapeIndex (integer, 0): which mesh of a multi-mesh file to load\n"
                    "- faceNormals (boolean, false): use face normals (faceted look), dropping vertex normals; "
                    "the file's own face-normal flag does the same\n"
                    "- maxSmoothAngle (float, unset): rebuild vertex normals, smoothing only across edges "
                    "whose faces bend by at most this many degrees\n"
                    "- flipNormals (boolean, false): flip geometric and shading normals\n"
                    "- toWorld (transform, identity): object-to-world transform");

}  // namespace lp
