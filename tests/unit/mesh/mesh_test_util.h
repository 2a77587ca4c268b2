// Helpers of the mesh-file tests: a scratch folder per test, shape creation through the
// registry, and a writer for Mitsuba's serialized format (zlib), independent of the loader.
#pragma once
#include "core/error.h"
#include "core/interrupt.h"
#include "core/plugin/plugin.h"
#include "core/properties.h"
#include "core/shape/shape.h"
#include "common/scratch.h"
#include <gtest/gtest.h>
#include <zlib.h>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace meshtest {

// A per-test scratch folder (tests/common/scratch.h).
struct ScratchDir : lptest::ScratchDir {
  ScratchDir() : lptest::ScratchDir("mesh") {}
};

inline std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline lp::Properties shapeProps(const std::string& type, const std::string& filename) {
  lp::Properties props(type);
  props.setString("filename", filename);
  return props;
}

inline std::shared_ptr<lp::Shape> createShape(const std::string& type, const lp::Properties& props) {
  return std::dynamic_pointer_cast<lp::Shape>(lp::PluginRegistry::instance().create(lp::ObjectKind::Shape, type, props));
}

// A copy of the world-space mesh, so that it outlives a temporary shape.
inline lp::TriangleMesh meshOf(const std::shared_ptr<lp::Shape>& shape) {
  return shape && shape->mesh() ? *shape->mesh() : lp::TriangleMesh();
}

// Little-endian byte appenders.
template <typename T>
void put(std::string& out, T value) {
  unsigned char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));  // the test machine is little endian (x86-64)
  out.append(reinterpret_cast<const char*>(raw), sizeof(T));
}

// One mesh for the serialized writer; empty arrays are left out of the file.
struct SerializedMesh {
  std::vector<double> positions, normals, uvs, colors;  // flat: xyz, xyz, uv, rgb
  std::vector<uint32_t> indices;
  std::string name = "mesh";
  bool doublePrecision = false;
  uint32_t extraFlags = 0;  // e.g. 0x0010 (face normals)
};

// Header + zlib stream of one mesh, following the layout in the Mitsuba manual.
inline std::string serializedBlock(const SerializedMesh& m, uint16_t version) {
  std::string payload;
  uint32_t flags = m.extraFlags | (m.doublePrecision ? 0x2000u : 0x1000u);
  if (!m.normals.empty()) flags |= 0x0001;
  if (!m.uvs.empty()) flags |= 0x0002;
  if (!m.colors.empty()) flags |= 0x0008;
  put<uint32_t>(payload, flags);
  if (version == 4) payload.append(m.name.c_str(), m.name.size() + 1);
  put<uint64_t>(payload, m.positions.size() / 3);
  put<uint64_t>(payload, m.indices.size() / 3);
  for (const auto* array : {&m.positions, &m.normals, &m.uvs, &m.colors})
    for (double v : *array) {
      if (m.doublePrecision) put<double>(payload, v);
      else put<float>(payload, float(v));
    }
  for (uint32_t i : m.indices) put<uint32_t>(payload, i);
  uLongf size = compressBound(uLong(payload.size()));
  std::string compressed(size, '\0');
  compress2(reinterpret_cast<Bytef*>(&compressed[0]), &size, reinterpret_cast<const Bytef*>(payload.data()),
            uLong(payload.size()), 6);
  compressed.resize(size);
  std::string block;
  put<uint16_t>(block, 0x041C);
  put<uint16_t>(block, version);
  return block + compressed;
}

// A whole file: the meshes one after the other, then the offset table and the count.
inline std::string serializedFile(const std::vector<SerializedMesh>& meshes, uint16_t version = 4) {
  std::string file;
  std::vector<uint64_t> offsets;
  for (const auto& m : meshes) {
    offsets.push_back(file.size());
    file += serializedBlock(m, version);
  }
  for (uint64_t o : offsets) {
    if (version == 4) put<uint64_t>(file, o);
    else put<uint32_t>(file, uint32_t(o));
  }
  put<uint32_t>(file, uint32_t(meshes.size()));
  return file;
}

}  // namespace meshtest
