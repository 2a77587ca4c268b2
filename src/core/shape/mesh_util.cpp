#include "core/shape/mesh_util.h"
#include "core/log.h"
#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace lp {

void failMeshFile(const Properties& props, const std::string& path, const std::string& message) {
  SourceLocation where = props.location("filename");
  if (!where.valid()) where = props.location();
  throw LoadError(where, path + ": " + message);
}

std::string readMeshFile(const Properties& props, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) failMeshFile(props, path, "cannot open the file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) failMeshFile(props, path, "reading the file failed");
  return bytes.str();
}

size_t dropDegenerateTriangles(TriangleMesh& mesh) {
  size_t kept = 0;
  const size_t count = mesh.triangleCount();
  for (size_t t = 0; t < count; ++t) {
    const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1], c = mesh.indices[3 * t + 2];
    if (a == b || b == c || a == c) continue;
    const Vec3d pa(mesh.positions[a]), pb(mesh.positions[b]), pc(mesh.positions[c]);
    const Vec3d n = glm::cross(pb - pa, pc - pa);
    if (n.x == 0.0 && n.y == 0.0 && n.z == 0.0) continue;
    mesh.indices[3 * kept] = a;
    mesh.indices[3 * kept + 1] = b;
    mesh.indices[3 * kept + 2] = c;
    ++kept;
  }
  mesh.indices.resize(3 * kept);
  return count - kept;
}

namespace {

// Union-find over the faces around one vertex (path halving).
struct FaceGroups {
  std::vector<uint32_t> parent;
  void reset(size_t n) {
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0u);
  }
  uint32_t find(uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(uint32_t a, uint32_t b) { parent[find(a)] = find(b); }
};

// The interior angle of a triangle at corner `k`, robust for thin triangles (atan2 form).
double cornerAngle(const Vec3d& p, const Vec3d& q, const Vec3d& r) {
  const Vec3d e1 = q - p, e2 = r - p;
  return std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
}

}  // namespace

void generateVertexNormals(TriangleMesh& mesh, const std::vector<Point3>& world,
                           const std::vector<uint32_t>& positionIdsIn, float maxAngleDegrees) {
  const size_t triCount = mesh.triangleCount(), vertexCount = mesh.positions.size();
  std::vector<uint32_t> positionIds = positionIdsIn;
  if (positionIds.empty()) {
    positionIds.resize(vertexCount);
    std::iota(positionIds.begin(), positionIds.end(), 0u);
  }
  const uint32_t idCount = positionIds.empty() ? 0 : *std::max_element(positionIds.begin(), positionIds.end()) + 1;

  // Unit face normals and the angle-weighted contribution of each corner.
  std::vector<Vec3d> faceNormal(triCount);
  std::vector<double> angle(3 * triCount);
  for (size_t t = 0; t < triCount; ++t) {
    const Vec3d p0(world[mesh.indices[3 * t]]), p1(world[mesh.indices[3 * t + 1]]), p2(world[mesh.indices[3 * t + 2]]);
    const Vec3d n = glm::cross(p1 - p0, p2 - p0);
    const double len = glm::length(n);
    faceNormal[t] = len > 0.0 ? n / len : Vec3d(0.0);
    angle[3 * t] = cornerAngle(p0, p1, p2);
    angle[3 * t + 1] = cornerAngle(p1, p2, p0);
    angle[3 * t + 2] = cornerAngle(p2, p0, p1);
  }

  // Corners around each position (compressed rows).
  std::vector<uint32_t> rowStart(idCount + 1, 0), corners(3 * triCount);
  for (uint32_t v : mesh.indices) ++rowStart[positionIds[v] + 1];
  for (uint32_t i = 0; i < idCount; ++i) rowStart[i + 1] += rowStart[i];
  std::vector<uint32_t> fill(rowStart.begin(), rowStart.end() - 1);
  for (uint32_t c = 0; c < 3 * triCount; ++c) corners[fill[positionIds[mesh.indices[c]]]++] = c;

  const bool creases = maxAngleDegrees >= 0.f;
  // A small tolerance keeps exactly coplanar faces together when maxSmoothAngle is 0.
  const double cosMax = std::cos(double(std::min(maxAngleDegrees, 180.f)) * Pi / 180.0) - 1e-9;
  std::vector<uint32_t> cornerGroup(3 * triCount);
  std::vector<Vec3d> groupNormal;
  FaceGroups groups;
  std::vector<std::pair<uint32_t, uint32_t>> edgeEnds;  // (other end of an edge, local corner)
  std::vector<uint32_t> localToGroup;
  for (uint32_t id = 0; id < idCount; ++id) {
    const uint32_t begin = rowStart[id], n = rowStart[id + 1] - begin;
    if (n == 0) continue;
    groups.reset(n);
    if (creases) {
      // Faces around this vertex that share an edge (same far end) and bend by at most the angle.
      edgeEnds.clear();
      for (uint32_t i = 0; i < n; ++i) {
        const uint32_t c = corners[begin + i], t = c / 3, k = c % 3;
        edgeEnds.push_back({positionIds[mesh.indices[3 * t + (k + 1) % 3]], i});
        edgeEnds.push_back({positionIds[mesh.indices[3 * t + (k + 2) % 3]], i});
      }
      std::sort(edgeEnds.begin(), edgeEnds.end());
      for (size_t a = 0; a < edgeEnds.size(); ++a)
        for (size_t b = a + 1; b < edgeEnds.size() && edgeEnds[b].first == edgeEnds[a].first; ++b) {
          const uint32_t ta = corners[begin + edgeEnds[a].second] / 3, tb = corners[begin + edgeEnds[b].second] / 3;
          if (glm::dot(faceNormal[ta], faceNormal[tb]) >= cosMax) groups.join(edgeEnds[a].second, edgeEnds[b].second);
        }
    } else {
      for (uint32_t i = 1; i < n; ++i) groups.join(i, 0);
    }
    localToGroup.assign(n, UINT32_MAX);
    for (uint32_t i = 0; i < n; ++i) {
      const uint32_t root = groups.find(i);
      if (localToGroup[root] == UINT32_MAX) {
        localToGroup[root] = uint32_t(groupNormal.size());
        groupNormal.push_back(Vec3d(0.0));
      }
      const uint32_t c = corners[begin + i], g = localToGroup[root];
      cornerGroup[c] = g;
      groupNormal[g] += angle[c] * faceNormal[c / 3];
    }
    for (uint32_t i = 0; i < n; ++i) {
      // Opposite faces can cancel out; the face's own normal is then the best guess.
      Vec3d& sum = groupNormal[cornerGroup[corners[begin + i]]];
      const double len = glm::length(sum);
      if (len > 1e-300 && std::isfinite(len)) continue;
      sum = faceNormal[corners[begin + i] / 3];
    }
  }

  // One normal per (vertex, group); a vertex used by several groups is split.
  std::vector<uint32_t> firstGroup(vertexCount, UINT32_MAX);
  std::unordered_map<uint64_t, uint32_t> copies;
  std::vector<Normal3> normals(vertexCount, Normal3(0.f));
  const bool hasUVs = !mesh.uvs.empty();
  for (uint32_t c = 0; c < 3 * triCount; ++c) {
    const uint32_t v = mesh.indices[c], g = cornerGroup[c];
    const double len = glm::length(groupNormal[g]);
    const Normal3 n = len > 0.0 ? Normal3(groupNormal[g] / len) : Normal3(0.f);
    if (firstGroup[v] == UINT32_MAX) {
      firstGroup[v] = g;
      normals[v] = n;
    } else if (firstGroup[v] != g) {
      const uint64_t key = (uint64_t(v) << 32) | g;
      auto it = copies.find(key);
      if (it == copies.end()) {
        it = copies.emplace(key, uint32_t(mesh.positions.size())).first;
        mesh.positions.push_back(mesh.positions[v]);
        if (hasUVs) mesh.uvs.push_back(mesh.uvs[v]);
        normals.push_back(n);
      }
      mesh.indices[c] = it->second;
    }
  }
  mesh.normals = std::move(normals);
}

namespace {

void validate(const Properties& props, const std::string& path, const TriangleMesh& mesh) {
  const size_t vertexCount = mesh.positions.size();
  if (mesh.indices.size() % 3 != 0) failMeshFile(props, path, "the index list is not made of triangles");
  if (!mesh.normals.empty() && mesh.normals.size() != vertexCount)
    failMeshFile(props, path, "the number of normals differs from the number of vertices");
  if (!mesh.uvs.empty() && mesh.uvs.size() != vertexCount)
    failMeshFile(props, path, "the number of texture coordinates differs from the number of vertices");
  if (vertexCount > UINT32_MAX) failMeshFile(props, path, "more than 2^32 vertices are not supported");
  for (size_t i = 0; i < mesh.indices.size(); ++i)
    if (mesh.indices[i] >= vertexCount)
      failMeshFile(props, path, "triangle " + std::to_string(i / 3) + " refers to vertex " +
                                    std::to_string(mesh.indices[i]) + ", but there are only " +
                                    std::to_string(vertexCount) + " vertices");
  for (size_t i = 0; i < vertexCount; ++i) {
    const Point3& p = mesh.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      failMeshFile(props, path, "vertex " + std::to_string(i) + " has a coordinate that is not a finite number");
  }
}

}  // namespace

void finishMeshFromFile(const Properties& props, const std::string& path, TriangleMesh& mesh,
                        std::vector<uint32_t> positionIds, bool fileWantsFaceNormals) {
  validate(props, path, mesh);
  if (!positionIds.empty() && positionIds.size() != mesh.positions.size())
    failMeshFile(props, path, "internal error: position ids do not match the vertices");
  const size_t dropped = dropDegenerateTriangles(mesh);
  if (dropped > 0) logDebug(path + ": dropped " + std::to_string(dropped) + " degenerate triangles");
  if (mesh.triangleCount() == 0) {
    // Real scenes hold such files (one of Bitterli's has 20 meshes whose vertices lie on a line);
    // Mitsuba renders them as nothing, and so does lightpath, after saying so once per file.
    SourceLocation where = props.location("filename");
    if (!where.valid()) where = props.location();
    logWarning(where, path + ": no triangle has a positive area; the shape is skipped");
    mesh.normals.clear();
    return;
  }

  const bool faceNormals = props.getBool("faceNormals", false);
  const bool creases = props.has("maxSmoothAngle");
  float maxAngle = -1.f;
  if (creases) {
    // Mitsuba 0.6 refuses the combination, since the two ask for opposite things.
    if (faceNormals) props.fail("maxSmoothAngle", "cannot be combined with faceNormals=true");
    maxAngle = props.getFloat("maxSmoothAngle");
    if (!(maxAngle >= 0.f) || !std::isfinite(maxAngle))
      props.fail("maxSmoothAngle", "must be an angle of at least 0 degrees, not " + std::to_string(maxAngle));
  }
  if ((faceNormals || fileWantsFaceNormals) && !creases) {
    mesh.normals.clear();
    return;
  }
  if (!creases && !mesh.normals.empty()) return;

  // Mitsuba measures angles and weights on the world-space mesh. n_obj = M^T n_world makes
  // MeshShape's inverse-transpose map the normal back to n_world exactly.
  const Transform toWorld = props.getTransform("toWorld", Transform());
  std::vector<Point3> world(mesh.positions.size());
  for (size_t i = 0; i < world.size(); ++i) world[i] = toWorld.point(mesh.positions[i]);
  generateVertexNormals(mesh, world, positionIds, maxAngle);
  if (!toWorld.isIdentity()) {
    const glm::mat3 toObject = glm::transpose(glm::mat3(toWorld.matrix()));
    for (auto& n : mesh.normals) n = toObject * n;
  }
}

}  // namespace lp
