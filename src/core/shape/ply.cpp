// The Stanford PLY shape (Mitsuba 0.6 `ply`), with its own small reader: ascii,
// binary_little_endian and binary_big_endian bodies; any scalar type; unknown elements and
// properties are skipped. Format reference: Greg Turk, "The PLY Polygon File Format" (1994).
#include "core/interrupt.h"
#include "core/plugin/builtin.h"
#include "core/shape/mesh_util.h"
#include "core/xml/paths.h"
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

namespace lp {

namespace {

enum class PlyType { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class PlyFormat { Ascii, BinaryLittleEndian, BinaryBigEndian };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::Float32;       // the item type for lists
  bool isList = false;
  PlyType countType = PlyType::UInt8;
};

struct PlyElement {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProperty> properties;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::Ascii;
  std::vector<PlyElement> elements;
  size_t bodyOffset = 0;
};

bool parseType(const std::string& s, PlyType& t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::Int8},     {"int8", PlyType::Int8},       {"uchar", PlyType::UInt8},
      {"uint8", PlyType::UInt8},   {"short", PlyType::Int16},     {"int16", PlyType::Int16},
      {"ushort", PlyType::UInt16}, {"uint16", PlyType::UInt16},   {"int", PlyType::Int32},
      {"int32", PlyType::Int32},   {"uint", PlyType::UInt32},     {"uint32", PlyType::UInt32},
      {"float", PlyType::Float32}, {"float32", PlyType::Float32}, {"double", PlyType::Float64},
      {"float64", PlyType::Float64}};
  for (const auto& [name, type] : names)
    if (s == name) {
      t = type;
      return true;
    }
  return false;
}

size_t typeSize(PlyType t) {
  switch (t) {
    case PlyType::Int8: case PlyType::UInt8: return 1;
    case PlyType::Int16: case PlyType::UInt16: return 2;
    case PlyType::Int32: case PlyType::UInt32: case PlyType::Float32: return 4;
    case PlyType::Float64: return 8;
  }
  return 1;
}

// Reads the header lines up to end_header; `fail` throws with a sentence.
template <typename Fail>
PlyHeader parseHeader(const std::string& bytes, Fail fail) {
  PlyHeader header;
  size_t end = bytes.find("\nend_header");
  if (end != std::string::npos) ++end;
  if (bytes.compare(0, 3, "ply") != 0 || (bytes.size() > 3 && bytes[3] != '\n' && bytes[3] != '\r'))
    fail("not a PLY file (it does not start with \"ply\")");
  if (end == std::string::npos) fail("the header has no end_header line (truncated?)");
  const size_t newline = bytes.find('\n', end);
  if (newline == std::string::npos) fail("the header ends without a line break (truncated?)");
  header.bodyOffset = newline + 1;

  std::istringstream lines(bytes.substr(0, end));
  std::string line;
  bool sawFormat = false;
  std::getline(lines, line);  // "ply"
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword;
    if (!(words >> keyword) || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string format, version;
      words >> format >> version;
      if (format == "ascii") header.format = PlyFormat::Ascii;
      else if (format == "binary_little_endian") header.format = PlyFormat::BinaryLittleEndian;
      else if (format == "binary_big_endian") header.format = PlyFormat::BinaryBigEndian;
      else fail("unsupported PLY format \"" + format + "\"");
      sawFormat = true;
    } else if (keyword == "element") {
      PlyElement element;
      std::string count;
      if (!(words >> element.name >> count) || count.find_first_not_of("0123456789") != std::string::npos)
        fail("malformed element line \"" + line + "\"");
      element.count = std::strtoull(count.c_str(), nullptr, 10);
      header.elements.push_back(element);
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("a property comes before any element");
      PlyProperty property;
      std::string type;
      words >> type;
      if (type == "list") {
        std::string countType, itemType;
        words >> countType >> itemType;
        property.isList = true;
        if (!parseType(countType, property.countType) || !parseType(itemType, property.type))
          fail("unsupported list property types in \"" + line + "\"");
        if (property.countType == PlyType::Float32 || property.countType == PlyType::Float64)
          fail("a list count must have an integer type in \"" + line + "\"");
      } else if (!parseType(type, property.type)) {
        fail("unsupported property type \"" + type + "\"");
      }
      if (!(words >> property.name)) fail("malformed property line \"" + line + "\"");
      header.elements.back().properties.push_back(property);
    } else {
      fail("unknown header line \"" + line + "\"");
    }
  }
  if (!sawFormat) fail("the header has no format line");
  return header;
}

// Reads one value at a time from the body, in the file's encoding, as a double.
class PlyBody {
 public:
  PlyBody(const std::string& bytes, const PlyHeader& header)
      : p_(bytes.data() + header.bodyOffset), end_(bytes.data() + bytes.size()), format_(header.format) {}
  // Returns false at the end of the data.
  bool next(PlyType type, double& value) {
    return format_ == PlyFormat::Ascii ? nextText(value) : nextBinary(type, value);
  }

 private:
  bool nextText(double& value) {
    while (p_ < end_ && std::isspace(static_cast<unsigned char>(*p_))) ++p_;
    if (p_ == end_) return false;
    char buffer[64];
    size_t n = 0;
    while (p_ < end_ && !std::isspace(static_cast<unsigned char>(*p_))) {
      if (n == sizeof(buffer) - 1) throw std::invalid_argument("a value is longer than 63 characters");
      buffer[n++] = *p_++;
    }
    buffer[n] = 0;
    char* stop = nullptr;
    value = std::strtod(buffer, &stop);
    if (stop != buffer + n) throw std::invalid_argument(std::string("\"") + buffer + "\" is not a number");
    return true;
  }
  bool nextBinary(PlyType type, double& value) {
    const size_t size = typeSize(type);
    unsigned char raw[8];
    // typeSize() is at most 8; saying so here also tells GCC 12, whose AVX-512 code for
    // std::reverse otherwise warns of a 32-byte write into raw.
    if (size > sizeof raw || size_t(end_ - p_) < size) return false;
    std::memcpy(raw, p_, size);
    p_ += size;
    const uint16_t probe = 1;
    const bool hostLittle = *reinterpret_cast<const unsigned char*>(&probe) == 1;
    if (hostLittle != (format_ == PlyFormat::BinaryLittleEndian)) std::reverse(raw, raw + size);
    switch (type) {
      case PlyType::Int8: value = double(int8_t(raw[0])); break;
      case PlyType::UInt8: value = double(raw[0]); break;
      case PlyType::Int16: { int16_t v; std::memcpy(&v, raw, 2); value = v; break; }
      case PlyType::UInt16: { uint16_t v; std::memcpy(&v, raw, 2); value = v; break; }
      case PlyType::Int32: { int32_t v; std::memcpy(&v, raw, 4); value = v; break; }
      case PlyType::UInt32: { uint32_t v; std::memcpy(&v, raw, 4); value = v; break; }
      case PlyType::Float32: { float v; std::memcpy(&v, raw, 4); value = v; break; }
      case PlyType::Float64: { std::memcpy(&value, raw, 8); break; }
    }
    return true;
  }

  const char* p_;
  const char* end_;
  PlyFormat format_;
};

// Which vertex property feeds which attribute (Mitsuba 0.6 accepts u/v, s/t, texture_u/_v).
int vertexRole(const std::string& name) {
  static const char* roles[][4] = {{"x"}, {"y"}, {"z"}, {"nx"}, {"ny"}, {"nz"},
                                   {"u", "s", "texture_u", "texture_s"}, {"v", "t", "texture_v", "texture_t"}};
  for (int r = 0; r < 8; ++r)
    for (const char* alias : roles[r])
      if (alias && name == alias) return r;
  return -1;
}

TriangleMesh loadPly(const Properties& props) {
  const std::string path = resolvePath(props, "filename");
  const bool flipTexCoords = props.getBool("flipTexCoords", false);
  props.markRead("srgb");  // vertex colours are not loaded, so their encoding does not matter
  auto fail = [&](const std::string& message) { failMeshFile(props, path, message); };
  const std::string bytes = readMeshFile(props, path);
  const PlyHeader header = parseHeader(bytes, fail);
  PlyBody body(bytes, header);
  // Each item of an element uses at least one byte, which bounds any up-front allocation.
  const size_t bodyBytes = bytes.size() - header.bodyOffset;

  TriangleMesh mesh;
  bool sawVertices = false, sawFaces = false, hasNormals = false, hasUVs = false;
  std::vector<uint32_t> polygon;
  try {
    for (const PlyElement& element : header.elements) {
      auto read = [&](PlyType type) {
        double v = 0.0;
        if (!body.next(type, v)) fail("the " + element.name + " data ends early (truncated file?)");
        return v;
      };
      auto readCount = [&](PlyType type) {
        const double n = read(type);
        if (!(n >= 0.0) || n != std::floor(n) || n > double(UINT32_MAX)) fail("invalid list length in " + element.name + " data");
        return uint64_t(n);
      };
      if (element.properties.empty()) continue;
      const bool isVertex = element.name == "vertex", isFace = element.name == "face";
      std::vector<int> roles(element.properties.size(), -1);
      int indexList = -1;
      if (isVertex) {
        if (sawVertices) fail("the file has two vertex elements");
        sawVertices = true;
        int present = 0;
        for (size_t i = 0; i < roles.size(); ++i) {
          if (!element.properties[i].isList) roles[i] = vertexRole(element.properties[i].name);
          if (roles[i] >= 0) present |= 1 << roles[i];
        }
        if ((present & 7) != 7) fail("the vertex element lacks one of the properties x, y, z");
        hasNormals = (present & 0x38) == 0x38;
        hasUVs = (present & 0xC0) == 0xC0;
        const size_t reserve = size_t(std::min<uint64_t>(element.count, bodyBytes));
        mesh.positions.reserve(reserve);
        if (hasNormals) mesh.normals.reserve(reserve);
        if (hasUVs) mesh.uvs.reserve(reserve);
      } else if (isFace) {
        sawFaces = true;
        for (size_t i = 0; i < roles.size(); ++i)
          if (element.properties[i].isList &&
              (element.properties[i].name == "vertex_indices" || element.properties[i].name == "vertex_index"))
            indexList = int(i);
        if (indexList < 0) fail("the face element has no vertex_indices list");
      }
      for (uint64_t item = 0; item < element.count; ++item) {
        if ((item & 0xFFFF) == 0) throwIfInterrupted();  // Ctrl-C inside a file of millions
        float values[8] = {0, 0, 0, 0, 0, 0, 0, 0};
        for (size_t i = 0; i < element.properties.size(); ++i) {
          const PlyProperty& property = element.properties[i];
          if (!property.isList) {
            const double v = read(property.type);
            if (roles[i] >= 0) values[roles[i]] = float(v);
            continue;
          }
          const uint64_t n = readCount(property.countType);
          if (int(i) != indexList) {
            for (uint64_t k = 0; k < n; ++k) read(property.type);
            continue;
          }
          polygon.clear();
          for (uint64_t k = 0; k < n; ++k) {
            const double v = read(property.type);
            if (!(v >= 0.0) || v != std::floor(v) || v > double(UINT32_MAX))
              fail("face " + std::to_string(item) + " has the invalid vertex index " + std::to_string(v));
            polygon.push_back(uint32_t(v));
          }
          // Polygons become fans around their first corner; faces with < 3 corners add nothing.
          for (size_t k = 1; k + 1 < polygon.size(); ++k)
            mesh.indices.insert(mesh.indices.end(), {polygon[0], polygon[k], polygon[k + 1]});
        }
        if (isVertex) {
          mesh.positions.emplace_back(values[0], values[1], values[2]);
          if (hasNormals) mesh.normals.emplace_back(values[3], values[4], values[5]);
          if (hasUVs) mesh.uvs.emplace_back(values[6], flipTexCoords ? 1.f - values[7] : values[7]);
        }
      }
    }
  } catch (const std::invalid_argument& e) {
    fail(std::string("bad ascii data: ") + e.what());
  }
  if (!sawVertices) fail("the file has no vertex element");
  if (!sawFaces) fail("the file has no face element (point clouds are not shapes)");
  finishMeshFromFile(props, path, mesh);
  return mesh;
}

}  // namespace

// Mitsuba 0.6 `ply`: a Stanford PLY triangle (or polygon) mesh.
class PlyShape : public MeshShape {
 public:
  explicit PlyShape(const Properties& props) : MeshShape(props, loadPly(props), "ply") {}
};

LP_REGISTER_BUILTIN(Shape, "ply", PlyShape,
                    "Stanford PLY mesh (ascii or binary, either byte order); polygons become fans.\n"
                    "- filename (string, required): the .ply file, relative to the scene file\n"
                    "- faceNormals (boolean, false): use face normals (faceted look), dropping vertex normals\n"
                    "- maxSmoothAngle (float, unset): rebuild vertex normals, smoothing only across edges "
                    "whose faces bend by at most this many degrees\n"
                    "- flipNormals (boolean, false): flip geometric and shading normals\n"
                    "- flipTexCoords (boolean, false): use 1 - v as the vertical texture coordinate\n"
                    "- srgb (boolean, true): accepted and ignored (vertex colours are not loaded)\n"
                    "- toWorld (transform, identity): object-to-world transform");

}  // namespace lp
