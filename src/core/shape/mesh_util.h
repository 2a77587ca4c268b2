// Helpers the mesh-file shapes (obj, ply, serialized) share: error reporting that names the
// file, validation, removal of degenerate triangles, and Mitsuba 0.6's vertex-normal policy
// (given normals, generated smooth normals, crease-aware normals with maxSmoothAngle, or
// face normals).
#pragma once
#include "core/properties.h"
#include "core/shape/shape.h"
#include <string>
#include <vector>

namespace lp {

// A LoadError at the scene's "filename" parameter (file:line), naming the mesh file.
[[noreturn]] void failMeshFile(const Properties& props, const std::string& path, const std::string& message);

// The whole file as bytes; a LoadError when it cannot be read.
std::string readMeshFile(const Properties& props, const std::string& path);

// Removes triangles that repeat a vertex or whose corners are collinear (zero area, tested in
// double precision). Returns how many were removed.
size_t dropDegenerateTriangles(TriangleMesh& mesh);

// Writes per-vertex normals: the angle-weighted average of the normals of the faces around each
// vertex (Thürmer and Wüthrich, "Computing vertex normals from polygonal facets", Journal of
// Graphics Tools 3(1), 1998). Corners that share a `positionIds` value are smoothed together, so
// vertices that a loader split only for their uv still share one normal. When
// `maxAngleDegrees` is positive or zero, two faces around a vertex are smoothed together only
// when they share an edge there and their normals differ by at most that angle (transitively
// around the vertex); vertices are split where this gives several normals. `worldPositions`
// (one per vertex, may equal mesh.positions) define the geometry the weights and angles are
// measured on.
void generateVertexNormals(TriangleMesh& mesh, const std::vector<Point3>& worldPositions,
                           const std::vector<uint32_t>& positionIds, float maxAngleDegrees = -1.f);

// The last steps every mesh loader shares, on an object-space mesh straight from the file:
// checks indices and coordinates, drops degenerate triangles, and settles the normals
// following Mitsuba 0.6: `faceNormals` (or `fileWantsFaceNormals`, the serialized flag) drops
// them; `maxSmoothAngle` rebuilds them crease-aware (an error together with faceNormals);
// otherwise a mesh without normals gets smooth ones. Generated normals are computed on the
// world-space geometry (as Mitsuba does) and stored in object space such that MeshShape's
// toWorld maps them back exactly. `positionIds` may be empty (each vertex is its own position).
void finishMeshFromFile(const Properties& props, const std::string& path, TriangleMesh& mesh,
                        std::vector<uint32_t> positionIds = {}, bool fileWantsFaceNormals = false);

}  // namespace lp
